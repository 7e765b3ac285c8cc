//! `fiveterm`: the report's five-term split (the project's extension of Mitsuba's format): its parameters,
//! their defaults and checks, and its render, a photon pass per render pass feeding the estimator of
//! [`walk`].

mod walk;

pub use walk::{FiveTerm, FiveTermState};

use super::params::{FloatParam, IntParam, Overrides};
use super::{params, params_mut, IntegratorPlugin, Nested, RenderJob, Rendering};
use crate::photon::{CausticParams, CausticTotals, PhotonFilter, ProgressiveCaustics};
use crate::plugin::{Props, Result};
use crate::render::PASS_SAMPLES;
use crate::scene::desc::{IntegratorDesc, IntegratorParams};
use crate::skip::{SkipKind, SkipSet, Skipped};
use std::cell::{Cell, RefCell};
use std::sync::Arc;
use std::time::{Duration, Instant};

/// Parameters of the five-term integrator (`<integrator type="fiveterm">`).
#[derive(Clone, Debug, PartialEq)]
pub struct FiveTermDesc {
    /// Fixed number of diffuse bounces; `None` uses Russian roulette.
    pub max_bounces: Option<u32>,
    /// Russian roulette: a fixed termination probability at every diffuse vertex (the report's 0.2), or
    /// `None` for roulette on the path throughput from the third diffuse vertex on (pbrt's and Mitsuba's
    /// rule), which spends fewer rays on paths that carry little.
    pub rr_termination: Option<f32>,
    /// Which of the five terms to render (bit `i` is term `i + 1`).
    pub terms: u8,
    /// Shadow rays per diffuse hit.
    pub shadow_rays: u32,
    /// Caustic photons per pass.
    pub caustic_photons: u32,
    /// Initial gather radius; `None` picks one from the scene size.
    pub radius: Option<f32>,
    /// Photons per k-nearest query.
    pub k_nearest: u32,
    /// Progressive radius reduction alpha (Knaus and Zwicker).
    pub alpha: f32,
    /// Density-estimation kernel.
    pub filter: PhotonFilter,
    /// How caustic light reaches the diffuse vertices behind the first.
    pub deep_caustics: DeepCaustics,
}

impl FiveTermDesc {
    /// What the photon passes are asked for.
    pub fn caustics(&self) -> CausticParams {
        CausticParams {
            caustic_photons: self.caustic_photons,
            radius: self.radius,
            k_nearest: self.k_nearest,
            alpha: self.alpha,
            filter: self.filter,
            needed: self.needs_photons(),
            deep_lookup: self.deep_lookup(),
        }
    }

    /// True when the terms asked for look caustic light up behind the first vertex (terms 3 and 4 with
    /// [`DeepCaustics::Photons`]).
    pub fn deep_lookup(&self) -> bool {
        self.deep_caustics == DeepCaustics::Photons && self.terms & 0b01100 != 0
    }

    /// True when the terms asked for read a photon map: term 5, term 4 (at the first vertex it sees through
    /// specular ones) or, with [`FiveTermDesc::deep_lookup`], term 3.
    pub fn needs_photons(&self) -> bool {
        self.terms & 0b11000 != 0 || self.deep_lookup()
    }
}

/// How the five-term integrator estimates caustic light (`N S+ L`) at the non-delta vertices behind the
/// first, where term 5's gather does not serve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum DeepCaustics {
    /// From a coarse gather over a thinned copy of the photon map (see
    /// [`crate::photon::CausticMap::with_deep`]).
    #[default]
    Photons,
    /// By the specular chain of the vertex's BSDF sample reaching an emitter.
    Traced,
}

impl DeepCaustics {
    /// The names the scene file's `deep_caustics` and `--deep-caustics` take.
    pub const NAMES: [&'static str; 2] = ["photons", "traced"];

    /// The estimator called `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "photons" => Some(Self::Photons),
            "traced" => Some(Self::Traced),
            _ => None,
        }
    }
}

impl Default for FiveTermDesc {
    fn default() -> Self {
        Self {
            max_bounces: None,
            rr_termination: None,
            terms: 0b11111,
            shadow_rays: 1,
            caustic_photons: 200_000,
            radius: None,
            k_nearest: 64,
            alpha: 2.0 / 3.0,
            filter: PhotonFilter::Box,
            deep_caustics: DeepCaustics::Photons,
        }
    }
}

impl IntegratorParams for FiveTermDesc {
    const PLUGIN: &'static str = "fiveterm";
}

const MAX_BOUNCES: IntParam = IntParam {
    name: "max_bounces",
    lo: -1,
    hi: u32::MAX as i64,
    refusal: "--depth {v}: `max_bounces` must be in [-1, 4294967295]",
};
const RR_TERMINATION: FloatParam = FloatParam {
    name: "rr_termination",
    ok: |v| v > 0.0 && v < 1.0,
    range: "in (0, 1)",
    refusal: "--rr {v}: the termination probability must lie in (0, 1)",
};
const CAUSTIC_PHOTONS: IntParam = IntParam {
    name: "caustic_photons",
    lo: 0,
    hi: u32::MAX as i64,
    refusal: "--photons {v}: `caustic_photons` must be in [0, 4294967295]",
};
const RADIUS: FloatParam =
    FloatParam { name: "radius", ok: |r| r > 0.0, range: "positive", refusal: "--radius {v}: must be positive" };
const K_NEAREST: IntParam =
    IntParam { name: "k_nearest", lo: 1, hi: u32::MAX as i64, refusal: "--k-nearest must be at least 1" };
const ALPHA: FloatParam = FloatParam {
    name: "alpha",
    ok: |a| a > 0.0 && a <= 1.0,
    range: "in (0, 1]",
    refusal: "--alpha {v}: must lie in (0, 1]",
};

/// Reads `<integrator type="fiveterm">`.
pub(super) fn read<'a, 'i>(p: &Props<'_, 'a, 'i>, _nested: &mut Nested<'_, 'a, 'i>) -> Result<IntegratorDesc> {
    let d = FiveTermDesc::default();
    let max_bounces = MAX_BOUNCES.read(p, -1)?;
    let rr_termination = match p.child(RR_TERMINATION.name) {
        Some(_) => Some(RR_TERMINATION.read(p, 0.2)?),
        None => d.rr_termination,
    };
    let terms = match p.string("terms")? {
        None => d.terms,
        Some((s, n)) => parse_terms(&s).map_err(|m| p.ctx.attr_err(n, "value", m))?,
    };
    let shadow_rays = p.int_in("shadow_rays", d.shadow_rays as i64, 1, u32::MAX as i64)? as u32;
    let caustic_photons = CAUSTIC_PHOTONS.read(p, d.caustic_photons as i64)? as u32;
    let radius = match p.child(RADIUS.name) {
        None => None,
        Some(_) => Some(RADIUS.read(p, 1.0)?),
    };
    let k_nearest = K_NEAREST.read(p, d.k_nearest as i64)? as u32;
    let alpha = ALPHA.read(p, d.alpha)?;
    let filter = named(p, "photon_filter", &PhotonFilter::NAMES, PhotonFilter::from_name)?.unwrap_or(d.filter);
    let deep_caustics =
        named(p, "deep_caustics", &DeepCaustics::NAMES, DeepCaustics::from_name)?.unwrap_or(d.deep_caustics);
    p.finish(&[
        "max_bounces",
        "rr_termination",
        "terms",
        "shadow_rays",
        "caustic_photons",
        "radius",
        "k_nearest",
        "alpha",
        "photon_filter",
        "deep_caustics",
    ])?;
    let max_bounces = u32::try_from(max_bounces).ok();
    let p = FiveTermDesc {
        max_bounces,
        rr_termination,
        terms,
        shadow_rays,
        caustic_photons,
        radius,
        k_nearest,
        alpha,
        filter,
        deep_caustics,
    };
    Ok(p.into())
}

/// The `<string>` `name` read by `from_name`, one of `names`; `None` when absent.
fn named<T>(p: &Props, name: &str, names: &[&str], from_name: impl Fn(&str) -> Option<T>) -> Result<Option<T>> {
    let Some((s, n)) = p.string(name)? else { return Ok(None) };
    let expected = match names.split_last() {
        Some((last, [])) => last.to_string(),
        Some((last, rest)) => format!("{} or {last}", rest.join(", ")),
        None => String::new(),
    };
    let unknown = || p.ctx.attr_err(n, "value", format!("unknown {name} \"{s}\"; expected {expected}"));
    from_name(&s).map(Some).ok_or_else(unknown)
}

/// `"1,2,5"` to the bit mask of terms 1..=5.
fn parse_terms(s: &str) -> std::result::Result<u8, String> {
    let mut mask = 0u8;
    for t in s.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty()) {
        match t.parse::<u8>() {
            Ok(k @ 1..=5) if mask & (1 << (k - 1)) == 0 => mask |= 1 << (k - 1),
            Ok(k @ 1..=5) => return Err(format!("term {k} is listed twice in \"{s}\"")),
            _ => return Err(format!("expected term numbers 1 to 5 such as \"1,2,3,4,5\", found \"{t}\"")),
        }
    }
    if mask == 0 {
        return Err("`terms` lists no term; expected e.g. \"1,2,3,4,5\"".to_string());
    }
    Ok(mask)
}

/// What renders with [`FiveTermDesc`].
pub(super) struct Plugin;

/// The row of `super::PLUGINS`.
pub(super) const PLUGIN: Plugin = Plugin;

impl IntegratorPlugin for Plugin {
    fn apply(&self, desc: &mut IntegratorDesc, o: &Overrides) -> std::result::Result<(), String> {
        let p = params_mut::<FiveTermDesc>(desc);
        if let Some(terms) = &o.terms {
            let list: Vec<String> = terms.iter().map(u8::to_string).collect();
            p.terms = parse_terms(&list.join(",")).map_err(|m| format!("--terms: {m}"))?;
        }
        if let Some(d) = o.depth {
            p.max_bounces = u32::try_from(MAX_BOUNCES.check(d as i64)?).ok();
        }
        if let Some(rr) = o.rr {
            p.rr_termination = Some(RR_TERMINATION.check(rr)?);
            p.max_bounces = None;
        }
        if let Some(n) = o.photons {
            p.caustic_photons = CAUSTIC_PHOTONS.check(n as i64)? as u32;
        }
        if let Some(r) = o.radius {
            p.radius = Some(RADIUS.check(r)?);
        }
        if let Some(k) = o.k_nearest {
            p.k_nearest = K_NEAREST.check(k as i64)? as u32;
        }
        if let Some(a) = o.alpha {
            p.alpha = ALPHA.check(a)?;
        }
        if let Some(name) = &o.deep_caustics {
            p.deep_caustics = DeepCaustics::from_name(name).ok_or(format!("--deep-caustics {name}: unknown"))?;
        }
        if let Some(name) = &o.photon_filter {
            p.filter = PhotonFilter::from_name(name).ok_or(format!("--photon-filter {name}: unknown"))?;
        }
        Ok(())
    }

    fn rays_per_sample(&self, _desc: &IntegratorDesc) -> u64 {
        // `scenes/cornell.xml` traces 4.4 with all terms.
        5
    }

    fn terms(&self, desc: &IntegratorDesc) -> u8 {
        params::<FiveTermDesc>(desc).terms
    }

    fn uses_photons(&self) -> bool {
        true
    }

    fn skipped(&self, desc: &IntegratorDesc, no_skip: SkipSet) -> Option<Skipped> {
        let p = params::<FiveTermDesc>(desc);
        let off: Vec<String> = (1..=5u8).filter(|t| p.terms & (1 << (t - 1)) == 0).map(|t| t.to_string()).collect();
        (!off.is_empty() && !no_skip.contains(SkipKind::Terms))
            .then(|| Skipped::new(SkipKind::Terms, format!("{} not asked for", off.join(", "))))
    }

    fn render(&self, desc: &IntegratorDesc, job: &RenderJob) -> Rendering {
        let p = params::<FiveTermDesc>(desc);
        let (scene, opts, no_skip) = (job.scene, job.opts, job.no_skip);
        let start = Instant::now();
        // Terms computed despite not being asked for need the photon map too.
        let computed =
            if no_skip.contains(SkipKind::Terms) { FiveTermDesc { terms: 0b11111, ..p.clone() } } else { p.clone() };
        let force = no_skip.contains(SkipKind::PhotonPass);
        let caustics = match ProgressiveCaustics::with_force(scene, &computed.caustics(), job.seed, force) {
            Err(skip) => {
                let it = Arc::new(FiveTerm { no_skip, ..FiveTerm::new(p.clone(), None) });
                let (film, stats) = crate::render::render(scene, &mut |_| it.clone(), opts, job.progress);
                return Rendering { film, stats, photons: CausticTotals::default(), photon_skip: Some(skip) };
            }
            Ok(caustics) => caustics,
        };
        let totals = RefCell::new(CausticTotals { time: start.elapsed(), ..CausticTotals::default() });
        // Photon time spent inside the render loop (passes after the first), which its clock counts.
        let in_loop = Cell::new(Duration::ZERO);
        let mut make = |pass: u32| {
            let (map, traced) = caustics.pass(scene, pass);
            totals.borrow_mut().add(&traced, &map, caustics.radius(pass));
            if pass > opts.first_sample / PASS_SAMPLES {
                in_loop.set(in_loop.get() + traced.time);
            }
            Arc::new(FiveTerm { no_skip, ..FiveTerm::new(p.clone(), Some(Arc::new(map))) })
        };
        let (film, mut stats) = crate::render::render(scene, &mut make, opts, job.progress);
        stats.render_time = stats.render_time.saturating_sub(in_loop.get());
        Rendering { film, stats, photons: totals.into_inner(), photon_skip: None }
    }
}
