//! Parsing of the literal values of Mitsuba's property tags; errors say what was found and what was expected.

/// A finite number that fits an `f32` (Mitsuba parses with `stof`, which rejects trailing text).
pub(crate) fn parse_f32(s: &str) -> Result<f32, String> {
    let t = s.trim();
    let v: f64 = t.parse().map_err(|_| format!("expected a number, found \"{s}\""))?;
    if !v.is_finite() {
        return Err(format!("expected a finite number, found \"{s}\""));
    }
    if v.abs() > f32::MAX as f64 {
        return Err(format!("\"{s}\" is out of range for a 32-bit float (at most about 3.4e38)"));
    }
    Ok(v as f32)
}

/// A whole number (no fraction, no exponent).
pub(crate) fn parse_int(s: &str) -> Result<i64, String> {
    s.trim().parse::<i64>().map_err(|_| format!("expected an integer, found \"{s}\""))
}

/// `true` or `false` (case-insensitive, as Mitsuba's `to_lower`).
pub(crate) fn parse_bool(s: &str) -> Result<bool, String> {
    match s.trim().to_ascii_lowercase().as_str() {
        "true" => Ok(true),
        "false" => Ok(false),
        _ => Err(format!("expected \"true\" or \"false\", found \"{s}\"")),
    }
}

/// Numbers separated by commas and/or whitespace, as Mitsuba's tokenizer.
pub(crate) fn parse_list(s: &str) -> Result<Vec<f32>, String> {
    s.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()).map(parse_f32).collect()
}

/// Exactly three numbers.
pub(crate) fn parse_vec3(s: &str) -> Result<[f32; 3], String> {
    match parse_list(s)?.as_slice() {
        &[x, y, z] => Ok([x, y, z]),
        other => Err(format!("expected three numbers \"x, y, z\", found {} in \"{s}\"", other.len())),
    }
}

/// Mitsuba 3's table of named indices of refraction (include/mitsuba/render/ior.h).
const IOR_TABLE: &[(&str, f32)] = &[
    ("vacuum", 1.0),
    ("helium", 1.000036),
    ("hydrogen", 1.000132),
    ("air", 1.000277),
    ("carbon dioxide", 1.00045),
    ("water", 1.3330),
    ("acetone", 1.36),
    ("ethanol", 1.361),
    ("carbon tetrachloride", 1.461),
    ("glycerol", 1.4729),
    ("benzene", 1.501),
    ("silicone oil", 1.52045),
    ("bromine", 1.661),
    ("water ice", 1.31),
    ("fused quartz", 1.458),
    ("pyrex", 1.470),
    ("acrylic glass", 1.49),
    ("polypropylene", 1.49),
    ("bk7", 1.5046),
    ("sodium chloride", 1.544),
    ("amber", 1.55),
    ("pet", 1.5750),
    ("diamond", 2.419),
];

/// The index of refraction of a named material (case-insensitive, as Mitsuba's `lookup_ior`).
pub(crate) fn named_ior(name: &str) -> Result<f32, String> {
    let lower = name.trim().to_ascii_lowercase();
    IOR_TABLE.iter().find(|(n, _)| *n == lower).map(|&(_, v)| v).ok_or_else(|| {
        let names: Vec<&str> = IOR_TABLE.iter().map(|(n, _)| *n).collect();
        format!(
            "unknown material \"{name}\" for an index of refraction; expected a number or one of: {}",
            names.join(", ")
        )
    })
}
