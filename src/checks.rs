//! The command line's options checked before any flight, with messages that give the
//! numbers: the harmonics the FMU's series holds, and a peak thrust bound that can (or
//! cannot) deliver the propellant's impulse within the burn window.

use crate::fmu::Sizes;

/// `--harmonics n`: 1 to what the FMU's series holds.
pub fn harmonics(n: usize, sizes: Sizes) -> Result<(), String> {
    let max = sizes.harmonics;
    if (1..=max).contains(&n) {
        Ok(())
    } else {
        Err(format!(
            "--harmonics {n}: the FMU's Fourier series holds 1 to {max} harmonics"
        ))
    }
}

/// A peak bound (`what` says which option set it) that must deliver `impulse` N s within a
/// `window` s burn: at least impulse / window.
pub fn peak(what: &str, peak: f64, impulse: f64, window: f64) -> Result<(), String> {
    if !(peak.is_finite() && peak > 0.0) {
        return Err(format!("{what}: the peak thrust {peak} N must be positive"));
    }
    let need = impulse / window;
    if peak < need {
        return Err(format!(
            "{what}: a peak of {peak:.1} N cannot deliver the propellant's impulse {impulse:.1} \
             N s within the {window:.2} s burn (it needs at least {need:.1} N)"
        ));
    }
    Ok(())
}

/// A count option within lo..=hi.
pub fn within(what: &str, n: usize, lo: usize, hi: usize) -> Result<(), String> {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        Err(format!("{what} {n}: must be {lo} to {hi}"))
    }
}

/// A sampling interval (`--dt`): positive.
pub fn interval(what: &str, dt: f64) -> Result<(), String> {
    if dt.is_nan() || dt <= 0.0 {
        return Err(format!("{what} {dt} must be positive"));
    }
    Ok(())
}

/// A number option that must be positive and finite.
pub fn positive(what: &str, x: Option<f64>) -> Result<(), String> {
    match x {
        Some(x) if !(x.is_finite() && x > 0.0) => Err(format!("{what} {x}: must be positive")),
        _ => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn harmonics_must_fit_the_fmus_series() {
        let sizes = Sizes {
            table_points: 64,
            harmonics: 12,
        };
        assert!(harmonics(12, sizes).is_ok() && harmonics(1, sizes).is_ok());
        assert_eq!(
            harmonics(40, sizes).unwrap_err(),
            "--harmonics 40: the FMU's Fourier series holds 1 to 12 harmonics"
        );
        assert!(harmonics(0, sizes).is_err());
    }

    #[test]
    fn a_peak_below_the_neutral_thrust_says_what_it_needs() {
        // The paper's: 10.84 kg * 9.81 * 196.5 s over 6.16 s is 3392.2 N.
        let impulse = 10.84 * 9.81 * 196.5;
        let e = peak("--peak-ratio 0.5", 0.5 * impulse / 6.16, impulse, 6.16).unwrap_err();
        assert_eq!(
            e,
            "--peak-ratio 0.5: a peak of 1696.1 N cannot deliver the propellant's impulse \
             20895.9 N s within the 6.16 s burn (it needs at least 3392.2 N)"
        );
        assert!(peak("x", 3392.2, impulse, 6.16).is_ok());
        assert!(peak("x", -1.0, impulse, 6.16)
            .unwrap_err()
            .contains("must be positive"));
        assert!(within("--nodes", 2, 3, 64).is_err() && within("--nodes", 3, 3, 64).is_ok());
        assert!(positive("--max-q", Some(0.0)).is_err() && positive("--max-q", None).is_ok());
    }
}
