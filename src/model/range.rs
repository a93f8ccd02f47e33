//! The declared range of a parameter or input: what values are physical,
//! and why (`model::param_spec` gives every row one).
//!
//! A [`RealRange`] is an interval with inclusive or exclusive ends,
//! optionally plus the value 0 with a stated meaning ("0 = derived from the
//! geometry", "0 = none") for rows where 0 selects a default. An
//! [`IntRange`] is an inclusive interval of integers (counts, teeth,
//! enumeration codes). Each carries the reason for its bounds, which the
//! error message and the generated table of docs/parameter_ranges.md show.
//!
//! **modelDescription.xml.** FMI 2.0 `min`/`max` are inclusive (FMI 2.0.4
//! sec. 2.2.7: value >= min, value <= max). [`RealRange::xml_bounds`] writes
//! the ends of the smallest closed interval holding every allowed value,
//! and only those ends that are allowed values themselves: an exclusive end
//! (> 0) is left out, since `min="0"` would claim that 0 is allowed.

/// One end of a [`RealRange`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Bound {
    /// The end value is allowed.
    Inclusive(f64),
    /// Values up to (not including) the end value are allowed.
    Exclusive(f64),
}

impl Bound {
    const fn value(self) -> f64 {
        match self {
            Bound::Inclusive(x) | Bound::Exclusive(x) => x,
        }
    }
}

/// The physical range of a Real parameter or input (SI units of the row).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RealRange {
    pub min: Bound,
    pub max: Bound,
    /// `Some(meaning)`: 0 is allowed as well, meaning this (e.g. "derived
    /// from the geometry").
    pub zero: Option<&'static str>,
    /// Why these bounds: the physical argument, in a few words.
    pub reason: &'static str,
}

/// `min <= x <= max` (both ends allowed), for `reason`.
pub const fn range(min: f64, max: f64, reason: &'static str) -> RealRange {
    RealRange {
        min: Bound::Inclusive(min),
        max: Bound::Inclusive(max),
        zero: None,
        reason,
    }
}

impl RealRange {
    /// The same range with 0 allowed besides, meaning `meaning`.
    pub const fn or_zero(self, meaning: &'static str) -> RealRange {
        RealRange {
            zero: Some(meaning),
            ..self
        }
    }

    /// The same range with an exclusive lower end.
    pub const fn above(self) -> RealRange {
        RealRange {
            min: Bound::Exclusive(self.min.value()),
            ..self
        }
    }

    /// The same range with an exclusive upper end.
    pub const fn below(self) -> RealRange {
        RealRange {
            max: Bound::Exclusive(self.max.value()),
            ..self
        }
    }

    /// Is `x` allowed? (NaN never is.)
    pub fn contains(&self, x: f64) -> bool {
        if self.zero.is_some() && x == 0.0 {
            return true;
        }
        let low = match self.min {
            Bound::Inclusive(m) => x >= m,
            Bound::Exclusive(m) => x > m,
        };
        let high = match self.max {
            Bound::Inclusive(m) => x <= m,
            Bound::Exclusive(m) => x < m,
        };
        low && high
    }

    /// The interval in words, e.g. "1e8 Pa <= youngsModulus <= 1.2e12 Pa"
    /// or "0 (derived from the geometry) or 1e-15 <= J1 <= 1e8 kg.m2".
    pub fn interval(&self, name: &str, unit: Option<&str>) -> String {
        let u = |x: f64| match unit {
            Some(u) => format!("{} {u}", number(x)),
            None => number(x),
        };
        let lo = match self.min {
            Bound::Inclusive(m) => format!("{} <= ", u(m)),
            Bound::Exclusive(m) => format!("{} < ", u(m)),
        };
        let hi = match self.max {
            Bound::Inclusive(m) => format!(" <= {}", u(m)),
            Bound::Exclusive(m) => format!(" < {}", u(m)),
        };
        let interval = format!("{lo}{name}{hi}");
        match self.zero {
            Some(meaning) => format!("0 ({meaning}) or {interval}"),
            None => interval,
        }
    }

    /// The message text of a value outside the range: the interval and why.
    pub fn allowed(&self, name: &str, unit: Option<&str>) -> String {
        format!("{} ({})", self.interval(name, unit), self.reason)
    }

    /// `Ok(x)` inside the range, else the [`RealRange::allowed`] text.
    pub fn check(&self, x: f64, name: &str, unit: Option<&str>) -> Result<f64, String> {
        if self.contains(x) {
            Ok(x)
        } else {
            Err(self.allowed(name, unit))
        }
    }

    /// FMI `min`/`max` (module docs): the ends of the smallest closed
    /// interval holding every allowed value, each only if it is allowed.
    pub fn xml_bounds(&self) -> (Option<f64>, Option<f64>) {
        let zero = self.zero.is_some();
        let min = match self.min {
            _ if zero && self.min.value() >= 0.0 => Some(0.0),
            Bound::Inclusive(m) => Some(m),
            Bound::Exclusive(_) => None,
        };
        let max = match self.max {
            _ if zero && self.max.value() <= 0.0 => Some(0.0),
            Bound::Inclusive(m) => Some(m),
            Bound::Exclusive(_) => None,
        };
        (min, max)
    }

    /// The smallest allowed value > 0 or the lower end (for tests and docs).
    pub fn lower(&self) -> f64 {
        self.min.value()
    }

    /// The upper end.
    pub fn upper(&self) -> f64 {
        self.max.value()
    }
}

/// An inclusive range of integers (counts, teeth, codes), for `reason`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntRange {
    pub min: i32,
    pub max: i32,
    pub reason: &'static str,
}

impl IntRange {
    pub fn contains(&self, n: i32) -> bool {
        (self.min..=self.max).contains(&n)
    }

    /// "5 <= z1 <= 2000 (why)".
    pub fn allowed(&self, name: &str) -> String {
        format!("{} <= {name} <= {} ({})", self.min, self.max, self.reason)
    }
}

/// A String parameter: at most `max_len` bytes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TextRange {
    pub max_len: usize,
    pub reason: &'static str,
}

impl TextRange {
    /// `Ok(text)` if it is short enough, else the message text.
    pub fn check<'a>(&self, text: &'a str, name: &str) -> Result<&'a str, String> {
        if text.len() <= self.max_len {
            Ok(text)
        } else {
            Err(self.allowed(name))
        }
    }

    pub fn allowed(&self, name: &str) -> String {
        format!("{name} of at most {} bytes ({})", self.max_len, self.reason)
    }
}

/// The declared range of one row: Real, Integer or String.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Range {
    Real(RealRange),
    Integer(IntRange),
    Text(TextRange),
}

impl Range {
    /// FMI `min`/`max` of the row, as numbers (module docs).
    pub fn xml_bounds(&self) -> (Option<f64>, Option<f64>) {
        match self {
            Range::Real(r) => r.xml_bounds(),
            Range::Integer(r) => (Some(f64::from(r.min)), Some(f64::from(r.max))),
            Range::Text(_) => (None, None),
        }
    }

    /// Why these bounds.
    pub fn reason(&self) -> &'static str {
        match self {
            Range::Real(r) => r.reason,
            Range::Integer(r) => r.reason,
            Range::Text(r) => r.reason,
        }
    }
}

/// A number in the shortest form that reads back to the same f64, with
/// exponents for very large and small magnitudes ("1e8", "0.001", "52.36").
pub fn number(x: f64) -> String {
    let a = x.abs();
    if a == 0.0 || (1.0e-3..1.0e6).contains(&a) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

/// Oil temperatures \[K\]: the input oilTemperature, the map's
/// oilTemperatureMin/Max and the temperatures of a viscosity table. Here,
/// not in `param_spec`, so that the table reader (`table_data`, which the
/// parameters hold) needs no import of the parameter specification.
pub const OIL_TEMPERATURE: RealRange = range(
    173.15,
    673.15,
    "-100 degC (below every lubricant's pour point) to 400 degC (above which every mineral or synthetic oil decomposes)",
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inclusive_exclusive_and_zero() {
        let r = range(1.0, 2.0, "why");
        assert!(r.contains(1.0) && r.contains(2.0) && !r.contains(0.0));
        assert!(!r.contains(f64::NAN));
        let r = range(0.0, 0.5, "why").below();
        assert!(r.contains(0.0) && !r.contains(0.5));
        let r = range(1e-15, 1e8, "why").or_zero("derived");
        assert!(r.contains(0.0) && !r.contains(1e-300) && r.contains(1.0));
        assert_eq!(
            r.interval("J1", Some("kg.m2")),
            "0 (derived) or 1e-15 kg.m2 <= J1 <= 1e8 kg.m2"
        );
    }

    /// FMI min/max only where the end is itself allowed (module docs).
    #[test]
    fn xml_bounds_are_allowed_values() {
        assert_eq!(range(1.0, 2.0, "").xml_bounds(), (Some(1.0), Some(2.0)));
        assert_eq!(range(0.0, 2.0, "").above().xml_bounds(), (None, Some(2.0)));
        assert_eq!(
            range(1e-15, 1e8, "").or_zero("d").xml_bounds(),
            (Some(0.0), Some(1e8))
        );
        for r in [
            range(1.0, 2.0, ""),
            range(0.0, 0.5, "").below(),
            range(3.0, 9.0, "").or_zero("d"),
        ] {
            let (lo, hi) = r.xml_bounds();
            for v in [lo, hi].into_iter().flatten() {
                assert!(r.contains(v), "{v} written but not allowed in {r:?}");
            }
        }
    }

    #[test]
    fn numbers_read_back() {
        for x in [1e8, 1.2e12, 0.001, 52.35987755982988, 1e-15, 0.0, -1e4] {
            assert_eq!(number(x).parse::<f64>().unwrap(), x);
        }
        assert_eq!(number(1e8), "1e8");
        assert_eq!(number(0.5), "0.5");
    }
}
