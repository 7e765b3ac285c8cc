//! The checks of integrator parameters that a scene file gives and the command line overrides: one rule
//! per parameter, read through `Props` from the file and applied to a flag's value by the same code.

use crate::plugin::{Props, Result};

/// The command line's integrator flags (`--depth`, `--terms`, ...), each overriding a parameter of the
/// integrator the scene names; which parameter, and whether it applies, is the plugin's to say.
#[derive(Clone, Debug, Default)]
pub struct Overrides {
    /// `--depth`.
    pub depth: Option<u32>,
    /// `--terms`, as listed.
    pub terms: Option<Vec<u8>>,
    /// `--rr`.
    pub rr: Option<f32>,
    /// `--photons`.
    pub photons: Option<u32>,
    /// `--radius`.
    pub radius: Option<f32>,
    /// `--k-nearest`.
    pub k_nearest: Option<u32>,
    /// `--alpha`.
    pub alpha: Option<f32>,
    /// `--photon-filter`.
    pub photon_filter: Option<String>,
    /// `--deep-caustics`.
    pub deep_caustics: Option<String>,
}

/// A `<float>` parameter with the range it must lie in, which its flag is held to as well (the flag's
/// message kept as the command line has always worded it).
pub struct FloatParam {
    /// Its name in the file.
    pub name: &'static str,
    /// Whether a value is accepted.
    pub ok: fn(f32) -> bool,
    /// The accepted range, for messages (`in (0, 1)`).
    pub range: &'static str,
    /// The flag's refusal, `{v}` standing for the value given.
    pub refusal: &'static str,
}

impl FloatParam {
    /// The file's value, or `default`.
    pub(crate) fn read(&self, p: &Props, default: f32) -> Result<f32> {
        p.float_in(self.name, default, self.ok, self.range)
    }

    /// The flag's value `v`, checked as the file's.
    pub fn check(&self, v: f32) -> std::result::Result<f32, String> {
        if (self.ok)(v) {
            Ok(v)
        } else {
            Err(self.refusal.replace("{v}", &v.to_string()))
        }
    }
}

/// An `<integer>` parameter with its bounds.
pub struct IntParam {
    /// Its name in the file.
    pub name: &'static str,
    /// Least value.
    pub lo: i64,
    /// Greatest value.
    pub hi: i64,
    /// The flag's refusal, `{v}` standing for the value given.
    pub refusal: &'static str,
}

impl IntParam {
    /// The file's value, or `default`.
    pub(crate) fn read(&self, p: &Props, default: i64) -> Result<i64> {
        p.int_in(self.name, default, self.lo, self.hi)
    }

    /// The flag's value `v`, checked as the file's.
    pub fn check(&self, v: i64) -> std::result::Result<i64, String> {
        if (self.lo..=self.hi).contains(&v) {
            Ok(v)
        } else {
            Err(self.refusal.replace("{v}", &v.to_string()))
        }
    }
}
