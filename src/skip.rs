//! Work a scene does not need, left out: the kinds of skip, the set that `--no-skip` turns off, and one
//! skip that fired (the pipeline's [`crate::pipeline::skipped`] records them for the summary).
//!
//! Every skip leaves the image bit-identical: the work it leaves out either adds exactly nothing (a shadow
//! ray multiplied by a zero BSDF, an empty photon map, a term nobody reads, a user geometry nothing hits) or
//! gives the same numbers by a shorter way (the one light without its CDF). Forced work draws from random
//! streams of its own, so it never shifts the numbers of the work that counts. The BVH build quality is a
//! choice, not a skip, but it is turned off the same way (forcing Embree's default, medium), and may break
//! ties between coincident triangles the other way. The light tree is a choice too, turned off the same way
//! (forcing the power pick): it changes the image by noise only. A forced photon pass to casters the
//! reachability test judged unreachable stores nothing unless the test missed a gap (see
//! `Casters::reachable`).

use std::fmt;
use std::str::FromStr;

/// A piece of work a render leaves out when the scene cannot use it.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SkipKind {
    /// The caustic photon pass, when no light reaches a specular surface (or no term reads the map).
    PhotonPass,
    /// Shadow rays from vertices whose BSDF has no non-delta lobe (their BSDF is zero for every light).
    SpecularShadowRays,
    /// The search of the power CDF when only one light has power.
    LightSelection,
    /// Embree user geometry (and its callbacks) when the scene has no spheres.
    UserGeometry,
    /// Five-term estimators of the terms not asked for, and the rays only they trace.
    Terms,
    /// Embree's build quality chosen from the scene size and the expected ray count.
    BvhQuality,
    /// The light tree chosen over the power pick for a scene with many lights.
    LightTree,
}

impl SkipKind {
    /// Every kind, in the order the summary lists them.
    pub const ALL: [SkipKind; 7] = [
        SkipKind::PhotonPass,
        SkipKind::SpecularShadowRays,
        SkipKind::LightSelection,
        SkipKind::UserGeometry,
        SkipKind::Terms,
        SkipKind::BvhQuality,
        SkipKind::LightTree,
    ];

    /// The name `--no-skip` takes.
    pub fn name(self) -> &'static str {
        match self {
            SkipKind::PhotonPass => "photons",
            SkipKind::SpecularShadowRays => "specular-shadow",
            SkipKind::LightSelection => "light-pick",
            SkipKind::UserGeometry => "user-geometry",
            SkipKind::Terms => "terms",
            SkipKind::BvhQuality => "bvh-quality",
            SkipKind::LightTree => "light-tree",
        }
    }

    /// What the summary calls the work left out.
    pub fn label(self) -> &'static str {
        match self {
            SkipKind::PhotonPass => "photon pass",
            SkipKind::SpecularShadowRays => "shadow rays at specular hits",
            SkipKind::LightSelection => "light selection",
            SkipKind::UserGeometry => "user geometry",
            SkipKind::Terms => "terms",
            SkipKind::BvhQuality => "bvh quality choice",
            SkipKind::LightTree => "light tree choice",
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

impl FromStr for SkipKind {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        SkipKind::ALL.into_iter().find(|k| k.name() == s).ok_or_else(|| {
            let names: Vec<&str> = SkipKind::ALL.iter().map(|k| k.name()).collect();
            format!("unknown skip '{s}' (expected all or a comma list of {})", names.join(", "))
        })
    }
}

/// A set of skip kinds: the ones `--no-skip` turns off.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct SkipSet(u8);

impl SkipSet {
    /// No kind: every skip is allowed.
    pub const NONE: SkipSet = SkipSet(0);
    /// Every kind.
    pub const ALL: SkipSet = SkipSet((1 << SkipKind::ALL.len()) - 1);

    /// True when `kind` is in the set.
    pub fn contains(self, kind: SkipKind) -> bool {
        self.0 & kind.bit() != 0
    }

    /// The set with `kind` added.
    pub fn with(self, kind: SkipKind) -> SkipSet {
        SkipSet(self.0 | kind.bit())
    }
}

impl FromStr for SkipSet {
    type Err = String;
    /// `all`, or a comma list of [`SkipKind::name`]s.
    fn from_str(s: &str) -> Result<Self, String> {
        if s.trim() == "all" {
            return Ok(SkipSet::ALL);
        }
        s.split(',').map(str::trim).filter(|n| !n.is_empty()).try_fold(SkipSet::NONE, |set, n| Ok(set.with(n.parse()?)))
    }
}

/// One skip that fired: the kind, and why the scene did not need the work.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Skipped {
    /// What was left out.
    pub kind: SkipKind,
    /// Why: `no spheres`, `one light`, ...
    pub why: String,
}

impl Skipped {
    /// A record of `kind` skipped because of `why`.
    pub fn new(kind: SkipKind, why: impl Into<String>) -> Self {
        Self { kind, why: why.into() }
    }
}

impl fmt::Display for Skipped {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} ({})", self.kind.label(), self.why)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_parse_back() {
        for k in SkipKind::ALL {
            assert_eq!(k.name().parse::<SkipKind>(), Ok(k));
            assert!(SkipSet::ALL.contains(k) && !SkipSet::NONE.contains(k));
        }
        let set: SkipSet = "photons, terms".parse().expect("list");
        assert!(set.contains(SkipKind::PhotonPass) && set.contains(SkipKind::Terms));
        assert!(!set.contains(SkipKind::LightSelection));
        assert_eq!("all".parse::<SkipSet>(), Ok(SkipSet::ALL));
        assert!("photons,nope".parse::<SkipSet>().is_err());
    }
}
