//! Numbers in messages.

/// A number for a message: plain where that is short, else in exponent form (`{}` writes
/// 1e300 with 301 digits).
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

#[cfg(test)]
mod tests {
    use super::num;

    #[test]
    fn short_numbers_stay_plain_and_long_ones_take_an_exponent() {
        assert_eq!(num(34.68), "34.68");
        assert_eq!(num(0.0), "0");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(-2.5e-7), "-2.5e-7");
        assert_eq!(num(f64::NAN), "NaN");
    }
}
