fn main() -> std::process::ExitCode {
    spanshade::cli::main()
}
