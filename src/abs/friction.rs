//! Tire-road friction `mu(lambda)` from look-up tables, linearly interpolated in slip: the
//! report's brake model is non-analytic because of them (section 3).

use crate::error::ConfigError;

/// The Burckhardt curve `mu(lambda) = c1 (1 - exp(-c2 lambda)) - c3 lambda`, from which the
/// built-in tables are generated.
pub fn burckhardt(c: [f64; 3], slip: f64) -> f64 {
    c[0] * (1.0 - libm::exp(-c[1] * slip)) - c[2] * slip
}

/// A built-in surface: its name in configurations, its label and its Burckhardt coefficients
/// (docs/references.md, ABS lab).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Surface {
    /// Name in configurations and in the data file (`asphalt_dry`).
    pub name: &'static str,
    /// Label for people (`asphalt, dry`).
    pub label: &'static str,
    /// `c1, c2, c3`.
    pub coefficients: [f64; 3],
}

/// The seven Burckhardt surfaces, in the order of the data file's columns.
pub const SURFACES: [Surface; 7] = [
    Surface {
        name: "asphalt_dry",
        label: "asphalt, dry",
        coefficients: [1.2801, 23.99, 0.52],
    },
    Surface {
        name: "asphalt_wet",
        label: "asphalt, wet",
        coefficients: [0.857, 33.822, 0.347],
    },
    Surface {
        name: "concrete_dry",
        label: "concrete, dry",
        coefficients: [1.1973, 25.168, 0.5373],
    },
    Surface {
        name: "cobblestone_dry",
        label: "cobblestone, dry",
        coefficients: [1.3713, 6.4565, 0.6691],
    },
    Surface {
        name: "cobblestone_wet",
        label: "cobblestone, wet",
        coefficients: [0.4004, 33.708, 0.1204],
    },
    Surface {
        name: "snow",
        label: "snow",
        coefficients: [0.1946, 94.129, 0.0646],
    },
    Surface {
        name: "ice",
        label: "ice",
        coefficients: [0.05, 306.39, 0.0],
    },
];

/// The built-in tables: slip in the first column, one column of `mu` per surface.
pub const DATA_FILE: &str = include_str!("../../data/mu_slip.csv");

/// The slip grid of the built-in tables: every 0.005 up to 0.3 (where the peaks are), then
/// every 0.025 up to 1; 89 points.
pub fn builtin_grid() -> Vec<f64> {
    let mut g: Vec<f64> = (0..=60).map(|i| i as f64 * 0.005).collect();
    g.extend((13..=40).map(|i| i as f64 * 0.025));
    g
}

/// The data file's text for the built-in surfaces (what `data/mu_slip.csv` holds).
pub fn builtin_csv() -> String {
    let mut out = String::from("slip");
    for s in &SURFACES {
        out.push(',');
        out.push_str(s.name);
    }
    out.push('\n');
    for slip in builtin_grid() {
        out.push_str(&format!("{slip:.3}"));
        for s in &SURFACES {
            out.push_str(&format!(",{:.6}", burckhardt(s.coefficients, slip)));
        }
        out.push('\n');
    }
    out
}

/// A `mu(lambda)` table: slip points in `[0, 1]`, strictly increasing, with `mu` in `[0, 2]`;
/// linear between points and constant beyond the ends.
#[derive(Clone, Debug, PartialEq)]
pub struct FrictionTable {
    slip: Vec<f64>,
    mu: Vec<f64>,
    peak: (f64, f64),
    /// Where to start looking for a slip's interval ([`Self::interval`]).
    buckets: Buckets,
}

/// The most buckets a table's lookup keeps (a table with points closer than its range over
/// this scans a few intervals after its bucket's first).
const MAX_BUCKETS: usize = 4096;

/// Equal buckets over the slip range, each with the interval its lower end falls in, so that
/// a lookup scans from there instead of searching the whole table: about as many buckets as
/// the range holds of the table's smallest spacing, so most buckets meet at most one point.
#[derive(Clone, Debug, PartialEq)]
struct Buckets {
    /// Buckets per unit of slip.
    scale: f64,
    /// Per bucket, the `i` of `s[i] <= lower end < s[i + 1]`.
    start: Vec<u32>,
}

impl Buckets {
    fn new(slip: &[f64]) -> Self {
        let (first, last) = (slip[0], slip[slip.len() - 1]);
        let gap = slip
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let count = ((last - first) / gap).ceil().clamp(1.0, MAX_BUCKETS as f64) as usize;
        let scale = count as f64 / (last - first);
        let start = (0..count)
            .map(|b| {
                let lower = first + b as f64 / scale;
                (slip.partition_point(|&x| x <= lower).max(1) - 1).min(slip.len() - 2) as u32
            })
            .collect();
        Self { scale, start }
    }
}

impl FrictionTable {
    /// Validates `(slip, mu)` pairs; `field` names them in errors.
    pub fn new(points: &[[f64; 2]], field: &str) -> Result<Self, ConfigError> {
        if points.len() < 2 {
            return Err(ConfigError::new(
                field,
                format!(
                    "must list at least 2 [slip, mu] points, got {}",
                    points.len()
                ),
            ));
        }
        for (i, &[s, m]) in points.iter().enumerate() {
            if !(s.is_finite() && (0.0..=1.0).contains(&s)) {
                return Err(ConfigError::new(
                    format!("{field}.{i}.0"),
                    format!("must be a slip in [0, 1], got {s}"),
                ));
            }
            if !(m.is_finite() && (0.0..=2.0).contains(&m)) {
                return Err(ConfigError::new(
                    format!("{field}.{i}.1"),
                    format!("must be a friction coefficient in [0, 2], got {m}"),
                ));
            }
            if i > 0 && s <= points[i - 1][0] {
                return Err(ConfigError::new(
                    format!("{field}.{i}.0"),
                    format!(
                        "must be sorted: slip points strictly increasing, got {s} after {}",
                        points[i - 1][0]
                    ),
                ));
            }
        }
        let slip: Vec<f64> = points.iter().map(|p| p[0]).collect();
        let mu: Vec<f64> = points.iter().map(|p| p[1]).collect();
        // The first highest point: on a flat top the smallest slip that reaches it.
        let mut peak = (slip[0], mu[0]);
        for (&s, &m) in slip.iter().zip(&mu) {
            if m > peak.1 + 1e-9 {
                peak = (s, m);
            }
        }
        let buckets = Buckets::new(&slip);
        Ok(Self {
            slip,
            mu,
            peak,
            buckets,
        })
    }

    /// The table of built-in surface `index` (into [`SURFACES`]), from the data file.
    pub fn builtin(index: usize) -> Self {
        let mut points = Vec::new();
        for line in DATA_FILE.lines().skip(1) {
            let cols: Vec<f64> = line
                .split(',')
                .map(|c| c.parse().unwrap_or(f64::NAN))
                .collect();
            points.push([cols[0], cols[index + 1]]);
        }
        Self::new(&points, SURFACES[index].name).expect("the committed data file is valid")
    }

    /// `mu` at `slip` (clamped into the table's range).
    #[inline(always)]
    pub fn mu(&self, slip: f64) -> f64 {
        let (s, m) = (&self.slip, &self.mu);
        let last = s.len() - 1;
        // NaN lands here too.
        if slip.is_nan() || slip <= s[0] {
            return m[0];
        }
        if slip >= s[last] {
            return m[last];
        }
        let i = self.interval(slip);
        let f = (slip - s[i]) / (s[i + 1] - s[i]);
        m[i] + f * (m[i + 1] - m[i])
    }

    /// The `i` of `s[i] <= slip < s[i + 1]` for a slip strictly inside the table: from the
    /// first interval of the slip's bucket, scanned forward (and back, should the bucket's
    /// rounding land one past), so it is the one interval the binary search finds
    /// ([`Self::interval_searched`]).
    #[inline(always)]
    fn interval(&self, slip: f64) -> usize {
        let s = &self.slip;
        let b = &self.buckets;
        // In range since s[0] < slip < s[last]; the cast saturates and the `min` holds it.
        let bucket = (((slip - s[0]) * b.scale) as usize).min(b.start.len() - 1);
        let mut i = b.start[bucket] as usize;
        while s[i + 1] <= slip {
            i += 1;
        }
        while s[i] > slip {
            i -= 1;
        }
        i
    }

    /// [`Self::interval`] as the textbook writes it: a binary search of the whole table (the
    /// randomized test holds the two equal).
    #[cfg(test)]
    fn interval_searched(&self, slip: f64) -> usize {
        self.slip.partition_point(|&x| x <= slip) - 1
    }

    /// The optimum slip `lambda*` and the peak `mu` (the first highest point).
    pub fn peak(&self) -> (f64, f64) {
        self.peak
    }

    /// The `(slip, mu)` points.
    pub fn points(&self) -> impl Iterator<Item = (f64, f64)> + '_ {
        self.slip.iter().copied().zip(self.mu.iter().copied())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn data_file_is_the_burckhardt_tables() {
        if std::env::var("SMCLAB_BLESS").is_ok() {
            std::fs::write(
                concat!(env!("CARGO_MANIFEST_DIR"), "/data/mu_slip.csv"),
                builtin_csv(),
            )
            .unwrap();
            return;
        }
        assert_eq!(
            DATA_FILE,
            builtin_csv(),
            "run with SMCLAB_BLESS=1 to regenerate"
        );
        assert!(builtin_grid().len() >= 41);
    }

    #[test]
    fn peaks_match_the_published_figures() {
        // lambda*, mu peak and mu at lambda = 1 from docs/references.md (ABS lab).
        let published = [
            (0.170, 1.170, 0.760),
            (0.131, 0.801, 0.510),
            (0.160, 1.090, 0.660),
            (0.400, 1.000, 0.700),
            (0.140, 0.380, 0.280),
            (0.060, 0.190, 0.130),
        ];
        for (i, &(l, m, m1)) in published.iter().enumerate() {
            let t = FrictionTable::builtin(i);
            let (ls, ms) = t.peak();
            assert!(
                (ls - l).abs() <= 0.006,
                "{}: lambda* {ls} vs {l}",
                SURFACES[i].name
            );
            assert!(
                (ms - m).abs() <= 0.006,
                "{}: mu peak {ms} vs {m}",
                SURFACES[i].name
            );
            assert!((t.mu(1.0) - m1).abs() <= 0.006, "{}", SURFACES[i].name);
        }
        let ice = FrictionTable::builtin(6);
        assert!((ice.peak().1 - 0.05).abs() < 1e-6 && ice.peak().0 <= 0.1);
    }

    #[test]
    fn interpolation_is_linear_and_clamped() {
        let t = FrictionTable::new(&[[0.0, 0.0], [0.2, 1.0], [1.0, 0.6]], "t").unwrap();
        assert_eq!(t.mu(0.1), 0.5);
        assert!((t.mu(0.6) - 0.8).abs() < 1e-12);
        assert_eq!(t.mu(-0.5), 0.0);
        assert_eq!(t.mu(2.0), 0.6);
        assert_eq!(t.mu(f64::NAN), 0.0);
        assert_eq!(t.peak(), (0.2, 1.0));
    }

    #[test]
    fn the_bucket_lookup_finds_the_binary_searchs_interval() {
        use proptest::prelude::*;
        use proptest::test_runner::{Config, TestRunner};
        // Tables of 2 to 120 points, spaced from 1e-9 to 0.3 (so some tables have more
        // points than buckets), and slips anywhere inside, on the points themselves too.
        let tables = prop::collection::vec((1e-9f64..0.3, 0.0f64..2.0), 2..120);
        let mut runner = TestRunner::new(Config::with_cases(300));
        runner
            .run(
                &(tables, prop::collection::vec(0.0f64..1.0, 50)),
                |(gaps, at)| {
                    let mut x = 0.0;
                    let mut points = Vec::new();
                    for &(gap, mu) in &gaps {
                        if x > 1.0 {
                            break;
                        }
                        points.push([x, mu]);
                        x += gap;
                    }
                    prop_assume!(points.len() >= 2);
                    let t = FrictionTable::new(&points, "t").unwrap();
                    let (first, last) = (points[0][0], points[points.len() - 1][0]);
                    let inside = at
                        .iter()
                        .map(|&a| first + a * (last - first))
                        .chain(points.iter().map(|p| p[0]))
                        .filter(|&s| s > first && s < last);
                    for s in inside {
                        prop_assert_eq!(t.interval(s), t.interval_searched(s), "slip {}", s);
                    }
                    Ok(())
                },
            )
            .unwrap();
        // Every built-in table, on a fine grid and at its points.
        for i in 0..SURFACES.len() {
            let t = FrictionTable::builtin(i);
            let grid = (1..100_000).map(|k| k as f64 * 1e-5);
            for s in grid.chain(builtin_grid()).filter(|&s| s > 0.0 && s < 1.0) {
                assert_eq!(t.interval(s), t.interval_searched(s), "slip {s}");
            }
        }
    }

    #[test]
    fn bad_tables_name_the_point() {
        let e = FrictionTable::new(&[[0.0, 0.1], [0.0, 0.2]], "road.0.table").unwrap_err();
        assert_eq!(e.field, "road.0.table.1.0");
        assert!(e.message.contains("sorted"));
        let e = FrictionTable::new(&[[0.0, 0.1], [1.5, 0.2]], "t").unwrap_err();
        assert_eq!(e.to_string(), "t.1.0 must be a slip in [0, 1], got 1.5");
        let e = FrictionTable::new(&[[0.0, f64::NAN], [1.0, 0.2]], "t").unwrap_err();
        assert_eq!(e.field, "t.0.1");
        assert!(FrictionTable::new(&[[0.0, 0.1]], "t").is_err());
    }
}
