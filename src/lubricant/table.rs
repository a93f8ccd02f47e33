//! A measured viscosity table eta(p, T) read from a CSV file (FMU parameter
//! `viscosityTable`, `viscosityModel` = 3).
//!
//! **File format.** UTF-8 text; blank lines and lines starting with `#` are
//! skipped; the first other line is the header
//! `temperature_K,pressure_Pa,viscosity_Pa_s`; every further line holds one
//! point: temperature \[K\] > 0, gauge pressure \[Pa\] >= 0, dynamic viscosity
//! \[Pa s\] > 0. Rows with the same temperature form one isotherm; within an
//! isotherm the pressures must rise strictly in file order, and each
//! isotherm needs at least [`MIN_POINTS_PER_ISOTHERM`] points. Isotherms may
//! come in any order.
//!
//! **Interpolation** (in ln(eta), so eta stays positive and the
//! exponential pressure dependence of LK2011 eq. (5) or Barus is
//! represented exactly where it is straight):
//! - in pressure, on each isotherm, the monotone piecewise-cubic Hermite
//!   interpolant (PCHIP) of Fritsch and Carlson, SIAM J. Numer. Anal. 17(2)
//!   238-246 (1980), with the interior slopes of Fritsch and Butland, SIAM J.
//!   Sci. Stat. Comput. 5(2) 300-304 (1984) (the weighted harmonic mean of the
//!   neighbouring secants, zero at a local extremum) and the shape-preserving
//!   three-point end slopes (as scipy's `PchipInterpolator`). It is C1, it
//!   reproduces the data, and it adds no extrema: a monotone table gives a
//!   monotone eta(p). Beyond the first and last pressure, ln(eta) is extended
//!   linearly with the end slope (the form of eq. (5) above pb).
//! - in temperature, linearly in ln(eta) between the two neighbouring
//!   isotherms (each evaluated at p first). Between rows of the LK2011 ATF
//!   table this is exact for eq. (5), whose ln(eta) is linear in ln(eta0),
//!   alpha1 and alpha2 (see `Lubricant::atf_row`). Outside the table's
//!   temperatures there is no data: [`ViscosityTable::at_temperature`]
//!   reports it (a one-temperature table is usable at that temperature only,
//!   within [`TEMPERATURE_TOLERANCE`]).

use std::sync::Arc;

pub use crate::model::error::{
    MIN_POINTS_PER_ISOTHERM, TABLE_HEADER, TableProblem, ViscosityTableError,
};
use crate::model::param_spec::OIL_TEMPERATURE;
use crate::model::params::{ModelParameters, ViscosityModel};
pub use crate::model::table_data::{IsothermData, TABLE_PRESSURE, TABLE_VISCOSITY, TableData};

/// Distance \[K\] within which an oil temperature counts as on a table
/// temperature (so a one-isotherm table is usable at its own temperature
/// given in degC with two decimals, and round-off of degC -> K is harmless).
pub const TEMPERATURE_TOLERANCE: f64 = 1.0e-6;

/// One isotherm: ln(eta) at rising pressures, with its PCHIP slopes.
#[derive(Clone, Debug, PartialEq)]
pub struct Isotherm {
    /// Temperature \[K\].
    pub temperature: f64,
    /// Pressures \[Pa\], strictly rising.
    pub pressure: Vec<f64>,
    /// ln(eta / (1 Pa s)) at each pressure.
    pub ln_viscosity: Vec<f64>,
    /// d ln(eta)/dp at each pressure \[1/Pa\] (PCHIP slopes).
    slope: Vec<f64>,
}

impl Isotherm {
    /// Builds the isotherm from points with strictly rising pressures (at
    /// least two; the caller checks [`MIN_POINTS_PER_ISOTHERM`]).
    pub fn new(temperature: f64, pressure: Vec<f64>, ln_viscosity: Vec<f64>) -> Self {
        let slope = pchip_slopes(&pressure, &ln_viscosity);
        Isotherm {
            temperature,
            pressure,
            ln_viscosity,
            slope,
        }
    }

    /// (ln eta, d ln eta/dp) at pressure p \[Pa\]: the PCHIP Hermite cubic on
    /// the interval holding p, linear with the end slope beyond the ends.
    pub fn eval(&self, p: f64) -> (f64, f64) {
        let (x, y, d) = (&self.pressure, &self.ln_viscosity, &self.slope);
        let n = x.len();
        if p <= x[0] {
            return (y[0] + d[0] * (p - x[0]), d[0]);
        }
        if p >= x[n - 1] {
            return (y[n - 1] + d[n - 1] * (p - x[n - 1]), d[n - 1]);
        }
        // x[k] < p < x[k + 1] (p strictly inside, so 1 <= idx <= n - 1).
        let k = x.partition_point(|&xi| xi <= p) - 1;
        hermite(x[k], x[k + 1], y[k], y[k + 1], d[k], d[k + 1], p)
    }
}

/// Value and derivative of the cubic Hermite interpolant on \[x0, x1\] with
/// values y0, y1 and slopes d0, d1, at x (t = (x - x0)/h):
/// y = h00 y0 + h10 h d0 + h01 y1 + h11 h d1, with h00 = 2t^3 - 3t^2 + 1,
/// h10 = t^3 - 2t^2 + t, h01 = -2t^3 + 3t^2, h11 = t^3 - t^2
/// (e.g. de Boor, "A Practical Guide to Splines", ch. IV).
pub fn hermite(x0: f64, x1: f64, y0: f64, y1: f64, d0: f64, d1: f64, x: f64) -> (f64, f64) {
    let h = x1 - x0;
    let t = (x - x0) / h;
    let (t2, t3) = (t * t, t * t * t);
    let value = (2.0 * t3 - 3.0 * t2 + 1.0) * y0
        + (t3 - 2.0 * t2 + t) * h * d0
        + (3.0 * t2 - 2.0 * t3) * y1
        + (t3 - t2) * h * d1;
    let slope = (6.0 * (t2 - t) * (y0 - y1)) / h
        + (3.0 * t2 - 4.0 * t + 1.0) * d0
        + (3.0 * t2 - 2.0 * t) * d1;
    (value, slope)
}

/// PCHIP slopes (Fritsch-Butland interior, shape-preserving three-point
/// ends; module header). Two points: the secant at both ends.
fn pchip_slopes(x: &[f64], y: &[f64]) -> Vec<f64> {
    let n = x.len();
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let delta: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
    if n == 2 {
        return vec![delta[0]; 2];
    }
    let mut d = vec![0.0; n];
    for k in 1..n - 1 {
        let (a, b) = (delta[k - 1], delta[k]);
        if a * b > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            d[k] = (w1 + w2) / (w1 / a + w2 / b);
        }
    }
    let end = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if s * d0 <= 0.0 {
            0.0
        } else if d0 * d1 <= 0.0 && s.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            s
        }
    };
    d[0] = end(h[0], h[1], delta[0], delta[1]);
    d[n - 1] = end(h[n - 2], h[n - 3], delta[n - 2], delta[n - 3]);
    d
}

/// A validated viscosity table: its isotherms sorted by temperature.
#[derive(Clone, Debug, PartialEq)]
pub struct ViscosityTable {
    /// The file it came from (for messages).
    pub path: String,
    pub isotherms: Vec<Isotherm>,
}

/// The table at one temperature: ln(eta) = (1 - w) ln eta_lo + w ln eta_hi.
#[derive(Clone, Debug, PartialEq)]
pub struct TableAtTemperature {
    table: Arc<ViscosityTable>,
    lower: usize,
    weight: f64,
}

impl TableAtTemperature {
    /// (ln eta, d ln eta/dp) at pressure p \[Pa\] (module header).
    pub fn eval(&self, p: f64) -> (f64, f64) {
        let lo = self.table.isotherms[self.lower].eval(p);
        if self.weight == 0.0 {
            return lo;
        }
        let hi = self.table.isotherms[self.lower + 1].eval(p);
        let w = self.weight;
        ((1.0 - w) * lo.0 + w * hi.0, (1.0 - w) * lo.1 + w * hi.1)
    }

    /// The file the table came from.
    pub fn path(&self) -> &str {
        &self.table.path
    }
}

fn number(column: &'static str, text: &str) -> Result<f64, TableProblem> {
    text.parse::<f64>()
        .ok()
        .filter(|v| v.is_finite())
        .ok_or_else(|| TableProblem::NotANumber {
            column,
            text: text.to_string(),
        })
}

/// Largest table file read \[bytes\]: 8 MiB, about 200,000 rows (a measured
/// table has tens to thousands). A bigger file is refused before it is read,
/// and a file that grows while it is read is cut there and refused.
pub const MAX_TABLE_BYTES: u64 = 8 * 1024 * 1024;

/// The path of a `file:` URI (`file:///abs`, `file://localhost/abs`,
/// `file:/abs`, or `file:rel` for a relative path), percent-decoded; `None`
/// for a text that is not a `file:` URI or another host's.
pub fn file_uri_path(uri: &str) -> Option<std::path::PathBuf> {
    let rest = uri.strip_prefix("file:")?;
    let rest = if let Some(r) = rest.strip_prefix("//") {
        // An authority: empty or localhost, then the absolute path.
        let (host, path) = r.split_at(r.find('/').unwrap_or(r.len()));
        if !(host.is_empty() || host.eq_ignore_ascii_case("localhost")) {
            return None;
        }
        path
    } else {
        rest
    };
    let decoded = percent_decode(rest)?;
    // file:///C:/dir on Windows: the drive letter follows the slash.
    #[cfg(windows)]
    let decoded = match decoded.strip_prefix('/') {
        Some(d) if d.as_bytes().get(1) == Some(&b':') => d.to_string(),
        _ => decoded,
    };
    Some(std::path::PathBuf::from(decoded))
}

/// %XX-decoding of a URI path (RFC 3986 sec. 2.1); `None` for a malformed
/// escape or a result that is not UTF-8.
fn percent_decode(text: &str) -> Option<String> {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        if bytes[i] == b'%' {
            let hex = text.get(i + 1..i + 3)?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(bytes[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

/// Where a table path is looked for: an absolute path (or `file:` URI) as
/// it is; a relative one first in the FMU's resources folder
/// (`resources`, the fmuResourceLocation URI of fmi2Instantiate), so a
/// table can ship inside the FMU, then in the working directory.
fn candidates(path: &str, resources: Option<&str>) -> Vec<std::path::PathBuf> {
    let given = if path.starts_with("file:") {
        file_uri_path(path).unwrap_or_else(|| path.into())
    } else {
        std::path::PathBuf::from(path)
    };
    if given.is_absolute() {
        return vec![given];
    }
    let mut out = Vec::new();
    if let Some(dir) = resources.and_then(file_uri_path) {
        out.push(dir.join(&given));
    }
    out.push(given);
    out
}

/// What a non-regular file is, for the message.
fn file_kind(t: std::fs::FileType) -> &'static str {
    #[cfg(unix)]
    {
        use std::os::unix::fs::FileTypeExt;
        if t.is_fifo() {
            return "a FIFO (named pipe)";
        }
        if t.is_char_device() {
            return "a character device";
        }
        if t.is_block_device() {
            return "a block device";
        }
        if t.is_socket() {
            return "a socket";
        }
    }
    if t.is_dir() {
        "a directory"
    } else {
        "not a regular file"
    }
}

/// Reads the regular file at `path` (shown as `shown` in messages) without
/// ever blocking: opened with O_NONBLOCK (a FIFO without a writer opens at
/// once instead of waiting), checked to be a regular file on the open
/// handle (no race with a file replaced in between), its size checked
/// against `MAX_TABLE_BYTES` before reading, and read through a limit.
fn read_regular(path: &std::path::Path, shown: &str) -> Result<String, ViscosityTableError> {
    use std::io::Read;
    let whole = |problem| ViscosityTableError {
        path: shown.to_string(),
        line: None,
        problem,
    };
    let io = |e: std::io::Error| {
        whole(if e.kind() == std::io::ErrorKind::NotFound {
            TableProblem::Missing
        } else {
            TableProblem::Unreadable(e.to_string())
        })
    };
    // Before opening: a path that exists but is not a regular file is never
    // opened (opening a device can have effects of its own).
    let meta = std::fs::metadata(path).map_err(io)?;
    if !meta.is_file() {
        return Err(whole(TableProblem::NotRegularFile {
            kind: file_kind(meta.file_type()),
        }));
    }
    let mut options = std::fs::OpenOptions::new();
    options.read(true);
    #[cfg(unix)]
    {
        use std::os::unix::fs::OpenOptionsExt;
        options.custom_flags(libc::O_NONBLOCK);
    }
    let file = options.open(path).map_err(io)?;
    let meta = file.metadata().map_err(io)?;
    if !meta.is_file() {
        return Err(whole(TableProblem::NotRegularFile {
            kind: file_kind(meta.file_type()),
        }));
    }
    if meta.len() > MAX_TABLE_BYTES {
        return Err(whole(TableProblem::TooLarge {
            bytes: meta.len(),
            limit: MAX_TABLE_BYTES,
        }));
    }
    let mut bytes = Vec::new();
    bytes
        .try_reserve_exact(meta.len() as usize)
        .map_err(|e| whole(TableProblem::Unreadable(e.to_string())))?;
    file.take(MAX_TABLE_BYTES + 1)
        .read_to_end(&mut bytes)
        .map_err(io)?;
    if bytes.len() as u64 > MAX_TABLE_BYTES {
        return Err(whole(TableProblem::TooLarge {
            bytes: bytes.len() as u64,
            limit: MAX_TABLE_BYTES,
        }));
    }
    String::from_utf8(bytes).map_err(|e| {
        whole(TableProblem::Unreadable(format!(
            "the file is not UTF-8 text ({e})"
        )))
    })
}

/// The warning of a table whose viscosity falls with pressure
/// (`model::table_data`), or `None`.
pub fn falling_viscosity_warning(data: &TableData) -> Option<String> {
    data.falling_viscosity().map(|(t, p0, p1, e0, e1)| {
        format!(
            "viscosityTable '{}': the viscosity falls with pressure at {t} K, from {e0} Pa s at \
             {p0} Pa to {e1} Pa s at {p1} Pa; lubricating oils thicken with pressure (check the \
             columns and units); the table is used as given",
            data.source
        )
    })
}

/// Reads the table `path` (the text of `viscosityTable`: a path or a
/// `file:` URI; a relative one is looked for in `resources`, the FMU's
/// resources folder URI, then in the working directory) once: the file
/// checks of `read_regular` (O_NONBLOCK, regular file, size limit), the
/// parse of [`ViscosityTable::parse_data`].
/// Returns the data and the warnings for the log.
pub fn load(
    path: &str,
    resources: Option<&str>,
) -> Result<(TableData, Vec<String>), ViscosityTableError> {
    if path.is_empty() {
        return Err(ViscosityTableError {
            path: String::new(),
            line: None,
            problem: TableProblem::Missing,
        });
    }
    let places = candidates(path, resources);
    let Some(found) = places.iter().find(|p| std::fs::symlink_metadata(p).is_ok()) else {
        let problem = if places.len() > 1 {
            TableProblem::MissingIn {
                tried: places.iter().map(|p| p.display().to_string()).collect(),
            }
        } else {
            TableProblem::Missing
        };
        return Err(ViscosityTableError {
            path: path.to_string(),
            line: None,
            problem,
        });
    };
    let shown = if found.as_os_str() == std::ffi::OsStr::new(path) {
        path.to_string()
    } else {
        format!("{path}' (found as '{}", found.display())
    };
    let text = read_regular(found, &shown)?;
    let data = ViscosityTable::parse_data(&found.display().to_string(), &text).map_err(|e| {
        ViscosityTableError {
            path: shown.clone(),
            ..e
        }
    })?;
    let warnings = falling_viscosity_warning(&data).into_iter().collect();
    Ok((data, warnings))
}

/// `params` with the viscosity table read, once, where the parameters ask
/// for one (`viscosityModel` 3 with `viscosityTable` set and not read yet;
/// also for a damping model that builds no lubricant, so a broken table is
/// an error whatever the damping model), and the notes for the log: the
/// table's warnings, or that a table is set but the viscosity model does
/// not use it. `resources`: the FMU's resources folder URI.
pub fn with_table<'a>(
    params: &'a ModelParameters,
    resources: Option<&str>,
) -> Result<(std::borrow::Cow<'a, ModelParameters>, Vec<String>), ViscosityTableError> {
    use std::borrow::Cow;
    let v = &params.viscosity;
    match v.model {
        ViscosityModel::Table if v.table.is_some() => Ok((Cow::Borrowed(params), Vec::new())),
        ViscosityModel::Table => {
            let (data, notes) = load(&v.table_path, resources)?;
            let mut loaded = params.clone();
            loaded.viscosity.table = Some(Arc::new(data));
            Ok((Cow::Owned(loaded), notes))
        }
        _ if !v.table_path.is_empty() => Ok((
            Cow::Borrowed(params),
            vec![format!(
                "viscosityTable '{}' is set but viscosityModel = {} does not use it (a table is \
                 used with viscosityModel = 3); the file was not read",
                v.table_path,
                v.model.code()
            )],
        )),
        _ => Ok((Cow::Borrowed(params), Vec::new())),
    }
}

impl ViscosityTable {
    /// Reads and validates the table file at `path` (format in the module
    /// header; relative to the working directory; `load` for the checks).
    pub fn read(path: &str) -> Result<Self, ViscosityTableError> {
        let (data, _) = load(path, None)?;
        Self::from_data(&data)
    }

    /// Validates the table text `text` of file `path` (module header).
    pub fn parse(path: &str, text: &str) -> Result<Self, ViscosityTableError> {
        Self::from_data(&Self::parse_data(path, text)?)
    }

    /// The interpolating table of validated `data` (`TableData::validate`;
    /// the PCHIP slopes are computed here).
    pub fn from_data(data: &TableData) -> Result<Self, ViscosityTableError> {
        data.validate().map_err(|problem| ViscosityTableError {
            path: data.source.clone(),
            line: None,
            problem,
        })?;
        Ok(ViscosityTable {
            path: data.source.clone(),
            isotherms: data
                .isotherms
                .iter()
                .map(|i| Isotherm::new(i.temperature, i.pressure.clone(), i.ln_viscosity.clone()))
                .collect(),
        })
    }

    /// Parses and checks the table text `text` of file `path` (module
    /// header) in O(n log n) for n rows: the rows are read in file order,
    /// sorted by temperature (stable, so each isotherm keeps the file order
    /// of its pressures) and grouped. Of several problems the one on the
    /// earliest line is reported.
    pub fn parse_data(path: &str, text: &str) -> Result<TableData, ViscosityTableError> {
        let at = |line: usize, problem| ViscosityTableError {
            path: path.to_string(),
            line: Some(line),
            problem,
        };
        let mut lines = text
            .lines()
            .enumerate()
            .map(|(i, l)| (i + 1, l.trim_start_matches('\u{feff}').trim()))
            .filter(|(_, l)| !l.is_empty() && !l.starts_with('#'));
        let Some((header_line, header)) = lines.next() else {
            return Err(ViscosityTableError {
                path: path.to_string(),
                line: None,
                problem: TableProblem::NoHeader,
            });
        };
        let normalized: Vec<&str> = header.split(',').map(str::trim).collect();
        if normalized.join(",") != TABLE_HEADER {
            return Err(at(
                header_line,
                TableProblem::BadHeader {
                    found: header.to_string(),
                },
            ));
        }
        // (temperature, pressure, ln eta, line) in file order.
        let mut rows: Vec<(f64, f64, f64, usize)> = Vec::new();
        for (line, text) in lines {
            let mut fields = text.split(',').map(str::trim);
            let (Some(t), Some(p), Some(eta), None) =
                (fields.next(), fields.next(), fields.next(), fields.next())
            else {
                return Err(at(
                    line,
                    TableProblem::FieldCount {
                        found: text.split(',').count(),
                    },
                ));
            };
            let t = number("temperature_K", t).map_err(|p| at(line, p))?;
            let p = number("pressure_Pa", p).map_err(|p| at(line, p))?;
            let eta = number("viscosity_Pa_s", eta).map_err(|p| at(line, p))?;
            // Finite by `number`, so plain comparisons are NaN-safe here.
            if t <= 0.0 {
                return Err(at(line, TableProblem::NonPositiveTemperature(t)));
            }
            if p < 0.0 {
                return Err(at(line, TableProblem::NegativePressure(p)));
            }
            if eta <= 0.0 {
                return Err(at(line, TableProblem::NonPositiveViscosity(eta)));
            }
            for (column, value, r, name, unit) in [
                ("temperature_K", t, OIL_TEMPERATURE, "temperature", "K"),
                ("pressure_Pa", p, TABLE_PRESSURE, "pressure", "Pa"),
                ("viscosity_Pa_s", eta, TABLE_VISCOSITY, "viscosity", "Pa.s"),
            ] {
                if !r.contains(value) {
                    return Err(at(
                        line,
                        TableProblem::OutOfRange {
                            column,
                            value,
                            allowed: r.allowed(name, Some(unit)),
                        },
                    ));
                }
            }
            rows.push((t, p, eta.ln(), line));
        }
        if rows.is_empty() {
            return Err(at(
                header_line,
                TableProblem::TooFewPoints {
                    temperature: f64::NAN,
                    count: 0,
                },
            ));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        // The earliest-line problem of the groups (pressures not rising,
        // too few points).
        let mut problem: Option<(usize, TableProblem)> = None;
        let mut keep = |line: usize, p: TableProblem| {
            if problem.as_ref().is_none_or(|(l, _)| line < *l) {
                problem = Some((line, p));
            }
        };
        let mut isotherms = Vec::new();
        for group in rows.chunk_by(|a, b| a.0 == b.0) {
            let t = group[0].0;
            for w in group.windows(2) {
                if w[1].1 <= w[0].1 {
                    keep(
                        w[1].3,
                        TableProblem::NonMonotonicPressure {
                            temperature: t,
                            pressure: w[1].1,
                            previous: w[0].1,
                            previous_line: w[0].3,
                        },
                    );
                    break;
                }
            }
            if group.len() < MIN_POINTS_PER_ISOTHERM {
                keep(
                    group[0].3,
                    TableProblem::TooFewPoints {
                        temperature: t,
                        count: group.len(),
                    },
                );
            }
            isotherms.push(IsothermData {
                temperature: t,
                pressure: group.iter().map(|r| r.1).collect(),
                ln_viscosity: group.iter().map(|r| r.2).collect(),
            });
        }
        if let Some((line, p)) = problem {
            return Err(at(line, p));
        }
        Ok(TableData {
            source: path.to_string(),
            isotherms,
        })
    }

    /// Lowest and highest temperature of the table \[K\].
    pub fn temperature_range(&self) -> (f64, f64) {
        (
            self.isotherms[0].temperature,
            self.isotherms[self.isotherms.len() - 1].temperature,
        )
    }

    /// The table at oil temperature `temperature` \[K\]: the two neighbouring
    /// isotherms and the linear weight (module header); an error outside the
    /// table's temperatures (beyond [`TEMPERATURE_TOLERANCE`]).
    pub fn at_temperature(
        self: &Arc<Self>,
        temperature: f64,
    ) -> Result<TableAtTemperature, ViscosityTableError> {
        let (lowest, highest) = self.temperature_range();
        if !(temperature >= lowest - TEMPERATURE_TOLERANCE
            && temperature <= highest + TEMPERATURE_TOLERANCE)
        {
            return Err(ViscosityTableError {
                path: self.path.clone(),
                line: None,
                problem: TableProblem::TemperatureOutside {
                    temperature,
                    lowest,
                    highest,
                },
            });
        }
        let n = self.isotherms.len();
        let t = temperature.clamp(lowest, highest);
        // Last isotherm at or below t, but never the last one when there are two or more.
        let k = (self.isotherms.partition_point(|iso| iso.temperature <= t))
            .saturating_sub(1)
            .min(n.saturating_sub(2));
        let weight = if n == 1 {
            0.0
        } else {
            let (t0, t1) = (
                self.isotherms[k].temperature,
                self.isotherms[k + 1].temperature,
            );
            (t - t0) / (t1 - t0)
        };
        Ok(TableAtTemperature {
            table: Arc::clone(self),
            lower: k,
            weight,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// PCHIP reproduces a straight line exactly (all secants equal, so every
    /// slope is that secant). Tolerance: round-off, 1e-12.
    #[test]
    fn pchip_is_exact_for_a_line() {
        let x = vec![0.0, 0.1, 0.35, 0.5, 1.2];
        let y: Vec<f64> = x.iter().map(|v| 2.0 + 3.0 * v).collect();
        let iso = Isotherm::new(300.0, x, y);
        for p in [-0.1, 0.0, 0.05, 0.2, 0.49, 0.9, 1.5] {
            let (v, d) = iso.eval(p);
            assert!((v - (2.0 + 3.0 * p)).abs() < 1e-12, "p = {p}: {v}");
            assert!((d - 3.0).abs() < 1e-12);
        }
    }

    /// Monotone data give a monotone interpolant (Fritsch-Carlson's
    /// property), even with a step in the data; the values are reproduced.
    #[test]
    fn pchip_preserves_monotonicity() {
        let x = vec![0.0, 1.0, 2.0, 3.0, 4.0, 5.0];
        let y = vec![0.0, 0.1, 0.2, 5.0, 5.1, 5.2];
        let iso = Isotherm::new(300.0, x.clone(), y.clone());
        for (xi, yi) in x.iter().zip(&y) {
            assert!((iso.eval(*xi).0 - yi).abs() < 1e-12);
        }
        let mut last = f64::NEG_INFINITY;
        for i in 0..=500 {
            let (v, d) = iso.eval(5.0 * i as f64 / 500.0);
            assert!(v >= last - 1e-12 && d >= -1e-12, "at {i}: {v} {d}");
            last = v;
        }
    }
}
