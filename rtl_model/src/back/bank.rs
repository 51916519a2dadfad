//! The setup bank as the iteration stage sees it: the iteration stage's text is generated
//! reading the bank's registers by their own names (`s_<word>`, as the model's arithmetic
//! reads the shadow bank); [`ports`] finds which words it reads and turns each into an input
//! port `bank_<word>`, which the setup stage drives from its register. So no list of the
//! stages' ports is kept by hand: a stage body (a method's, too) may read any setup word.

/// `s_g_x` -> `bank_g_x`.
pub fn port_name(word: &str) -> String {
    format!("bank_{}", word.strip_prefix("s_").unwrap_or(word))
}

/// `text` with every identifier that is a word of `setup` (name, width) renamed to its port
/// name, and the words it reads, in `setup`'s order.
pub fn ports(text: &str, setup: &[(String, u32)]) -> (String, Vec<(String, u32)>) {
    let mut out = String::with_capacity(text.len());
    let mut used = vec![false; setup.len()];
    let mut rest = text;
    while let Some(start) = rest.find(|c: char| c.is_ascii_alphabetic() || c == '_') {
        // a number's base letter or digits (4'h3f, 12'd7) is not an identifier
        let prev = rest[..start].chars().last();
        let end = rest[start..]
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_' || c == '$'))
            .map_or(rest.len(), |e| start + e);
        let word = &rest[start..end];
        out.push_str(&rest[..start]);
        let ident = !matches!(prev, Some(c) if c == '\'' || c.is_ascii_digit());
        match setup.iter().position(|(n, _)| n == word) {
            Some(k) if ident && word.starts_with("s_") => {
                used[k] = true;
                out.push_str(&port_name(word));
            }
            _ => out.push_str(word),
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    let list = setup
        .iter()
        .zip(used)
        .filter(|(_, u)| *u)
        .map(|(w, _)| w.clone())
        .collect();
    (out, list)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_the_banks_words_become_ports() {
        let setup = [
            ("s_g_x".to_string(), 14),
            ("s_len".to_string(), 9),
            ("s_r".to_string(), 12),
            ("step".to_string(), 3),
        ];
        let (t, used) = ports(
            "wire [13:0] hx_g_x = load ? s_g_x : it_g_x;  // v_s_g_x s_gx\n    it_len <= s_len; step 4'hs_r",
            &setup,
        );
        assert_eq!(
            t,
            "wire [13:0] hx_g_x = load ? bank_g_x : it_g_x;  // v_s_g_x s_gx\n    it_len <= bank_len; step 4'hs_r"
        );
        assert_eq!(used, [("s_g_x".to_string(), 14), ("s_len".to_string(), 9)]);
    }
}
