//! Means and 95 % confidence intervals over seeds, with Student's t.
//!
//! For n samples x_i the interval is `mean ± t_{0.975, n−1} · s / √n`, with s the sample
//! standard deviation (divisor n − 1). One sample has no spread to estimate, so its
//! interval is undefined (`None`), never zero.

/// `t_{0.975, df}` for df = 1 to 30 (two-sided 95 %), from the standard tables.
const T_975: [f64; 30] = [
    12.706_204_736,
    4.302_652_730,
    3.182_446_305,
    2.776_445_105,
    2.570_581_836,
    2.446_911_851,
    2.364_624_252,
    2.306_004_135,
    2.262_157_163,
    2.228_138_852,
    2.200_985_160,
    2.178_812_830,
    2.160_368_656,
    2.144_786_688,
    2.131_449_546,
    2.119_905_299,
    2.109_815_578,
    2.100_922_040,
    2.093_024_054,
    2.085_963_447,
    2.079_613_845,
    2.073_873_068,
    2.068_657_610,
    2.063_898_562,
    2.059_538_553,
    2.055_529_439,
    2.051_830_516,
    2.048_407_142,
    2.045_229_642,
    2.042_272_456,
];

/// The 0.975 quantile of the standard normal distribution.
const Z_975: f64 = 1.959_963_985;

/// `t_{0.975, df}`: the table up to 30 degrees of freedom, beyond it the Cornish-Fisher
/// expansion `z + (z³ + z)/(4 df) + (5z⁵ + 16z³ + 3z)/(96 df²)`, within 1e-4 of the exact
/// value there. `None` for df = 0.
pub fn t_975(df: usize) -> Option<f64> {
    match df {
        0 => None,
        1..=30 => Some(T_975[df - 1]),
        _ => {
            let (z, n) = (Z_975, df as f64);
            Some(
                z + (z.powi(3) + z) / (4.0 * n)
                    + (5.0 * z.powi(5) + 16.0 * z.powi(3) + 3.0 * z) / (96.0 * n * n),
            )
        }
    }
}

/// The mean of a sample and its 95 % confidence interval.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct MeanCi {
    /// Number of samples.
    pub n: usize,
    /// The sample mean.
    pub mean: f64,
    /// The sample standard deviation (divisor n − 1); `None` for one sample.
    pub sd: Option<f64>,
    /// Half the width of the 95 % interval, `t · sd / √n`; `None` for one sample.
    pub half_width: Option<f64>,
}

impl MeanCi {
    /// Mean and interval of `xs`; `None` for an empty sample.
    pub fn of(xs: &[f64]) -> Option<MeanCi> {
        let n = xs.len();
        if n == 0 {
            return None;
        }
        let mean = xs.iter().sum::<f64>() / n as f64;
        let sd = (n > 1).then(|| {
            let ss: f64 = xs.iter().map(|x| (x - mean).powi(2)).sum();
            (ss / (n - 1) as f64).sqrt()
        });
        let half_width = sd.zip(t_975(n - 1)).map(|(s, t)| t * s / (n as f64).sqrt());
        Some(MeanCi {
            n,
            mean,
            sd,
            half_width,
        })
    }

    /// The interval's lower end.
    pub fn low(&self) -> Option<f64> {
        self.half_width.map(|h| self.mean - h)
    }

    /// The interval's upper end.
    pub fn high(&self) -> Option<f64> {
        self.half_width.map(|h| self.mean + h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn known_sample() {
        let m = MeanCi::of(&[1.0, 2.0, 3.0, 4.0, 5.0]).unwrap();
        assert_eq!(m.n, 5);
        assert!((m.mean - 3.0).abs() < 1e-12);
        assert!((m.sd.unwrap() - 1.581_138_8).abs() < 1e-6);
        assert!((t_975(4).unwrap() - 2.776_4).abs() < 1e-4);
        assert!((m.half_width.unwrap() - 1.963_2).abs() < 1e-4);
        assert!((m.low().unwrap() - 1.036_8).abs() < 1e-4);
        assert!((m.high().unwrap() - 4.963_2).abs() < 1e-4);
    }

    #[test]
    fn one_sample_has_no_interval() {
        let m = MeanCi::of(&[7.0]).unwrap();
        assert_eq!(m.mean, 7.0);
        assert_eq!(
            (m.sd, m.half_width, m.low(), m.high()),
            (None, None, None, None)
        );
        assert!(MeanCi::of(&[]).is_none());
    }

    #[test]
    fn two_samples_use_t_with_one_degree_of_freedom() {
        // sd of [0, 2] is √2; half-width 12.706 · √2 / √2.
        let m = MeanCi::of(&[0.0, 2.0]).unwrap();
        assert!((m.half_width.unwrap() - 12.706_204_736).abs() < 1e-9);
    }

    #[test]
    fn t_beyond_the_table_is_close_to_exact() {
        // Exact values: df 40 → 2.021075, 60 → 2.000298, 120 → 1.979930.
        for (df, exact) in [(40, 2.021_075), (60, 2.000_298), (120, 1.979_930)] {
            assert!((t_975(df).unwrap() - exact).abs() < 1e-4, "df {df}");
        }
        assert!(t_975(0).is_none());
        // The table is decreasing and stays above z.
        for df in 1..200 {
            assert!(t_975(df).unwrap() > t_975(df + 1).unwrap());
            assert!(t_975(df).unwrap() > Z_975);
        }
    }
}
