//! spanshade library
