//! A nested BSDF queried in a perturbed shading frame: what Mitsuba 3's `normalmap` and `bumpmap` share
//! (its `PerturbedBSDF`, since 3.7.1).
//!
//! Each adapter gives a perturbed normal in the local shading frame ([`FrameMap::perturbation`]); the
//! frame around it takes `(1, 0, 0)` made orthogonal to it as its first tangent. With
//! `flip_invalid_normals` (the default) a normal that faces away from the viewer `wo` has its tangential
//! part negated, `(-x, -y, z)`, so that the viewer is never below it (Schüssler et al. 2017, section
//! 5.1's flipping, as Mitsuba). A query turns `wo` and `wi` into the frame and asks the nested BSDF there; a
//! `wi` on different sides of the two normals is black (Mitsuba's `cos_theta(wo) cos_theta(wo') > 0`, its
//! `wo` being our `wi`).
//!
//! Mitsuba's nested `eval` includes the cosine about the perturbed normal: its value is
//! `f'(wo', wi') |cos theta_i'|`. Ours is `f` without the cosine, which the integrators multiply by
//! `|cos theta_i|` about the unperturbed normal, so [`Perturbed::eval`] returns
//! `f'(wo', wi') |cos theta_i'| / |cos theta_i|` and the product is Mitsuba's. With
//! `use_shadowing_function` (the default) the value is also scaled by the microfacet shadowing term of
//! Conty Estevez et al. 2019 ("A Microfacet-Based Shadowing Function to Solve the Bump Terminator
//! Problem", equations 3 and 4): `G = 2 / (1 + sqrt(1 + a^2 tan^2 theta_i))`, `a^2 = min(tan^2 theta_n / 8, 1)`,
//! `theta_n` the perturbed normal's angle to the unperturbed one. A rotation keeps solid angles, so the pdf is
//! the nested one.
//!
//! A radiance sample keeps the nested weight `f' |cos theta_i'| / pdf`, times `G`. An importance sample (a
//! photon) follows the adjoint, `f'(wi', wo') |cos theta_o'| / |cos theta_o| G(wo)`: the nested weight times
//! `|cos theta_o'| |cos theta_i| / (|cos theta_o| |cos theta_i'|)` and `G(wo)` (Veach's thesis, section 5.3,
//! on the adjoint of shading normals). The flip depends on the viewer, which for a photon is the direction
//! it leaves in, not known before it is sampled: a photon takes the flip of the direction it arrives
//! from, which is the adjoint exactly wherever the two directions agree on the flip (everywhere the map's
//! normals face both of them), and Mitsuba, which traces no photons, has nothing to compare the rest with.

use super::{Bsdf, BsdfSample, Lobes, ShadingPoint, Transport};
use crate::color::Rgb;
use crate::geometry::Frame;
use crate::plugin::Props;
use crate::plugin::Result;
use glam::{Vec2, Vec3};
use std::fmt::Debug;
use std::sync::Arc;

/// Where the shading normal turns.
pub trait FrameMap: Send + Sync + Debug + 'static {
    /// The perturbed normal at `at`, in the local shading frame, not normalised (Mitsuba's
    /// `perturbation`).
    fn perturbation(&self, at: &ShadingPoint) -> Vec3;
}

/// `tan^2 theta` of a direction in the local frame (Mitsuba's `Frame3f::tan_theta_2`).
#[inline]
fn tan2(v: Vec3) -> f32 {
    let c2 = v.z * v.z;
    (1.0 - c2).max(0.0) / c2
}

/// Conty Estevez et al.'s shadowing term for the unit perturbed normal `n` and direction `w`, both in the
/// unperturbed local frame (see the module docs).
#[inline]
pub fn shadow_terminator(n: Vec3, w: Vec3) -> f32 {
    let a2 = (0.125 * tan2(n)).min(1.0);
    2.0 / (1.0 + (1.0 + a2 * tan2(w)).sqrt())
}

/// A nested BSDF in the frame `map` gives (see the module docs).
#[derive(Debug)]
pub struct Perturbed<M> {
    /// Where the shading normal turns.
    pub map: M,
    /// The BSDF queried in the turned frame.
    pub nested: Arc<dyn Bsdf>,
    /// Mitsuba's `flip_invalid_normals`.
    pub flip_invalid_normals: bool,
    /// Mitsuba's `use_shadowing_function`.
    pub use_shadowing_function: bool,
}

impl<M: FrameMap> Perturbed<M> {
    /// The adapter with Mitsuba's defaults (both corrections on).
    pub fn new(map: M, nested: Arc<dyn Bsdf>) -> Self {
        Self { map, nested, flip_invalid_normals: true, use_shadowing_function: true }
    }

    /// The perturbed frame at `at` as the viewer `wo` sees it.
    #[inline]
    pub fn frame(&self, at: &ShadingPoint, wo: Vec3) -> Frame {
        let mut n = self.map.perturbation(at);
        if self.flip_invalid_normals && wo.z * wo.dot(n) <= 0.0 {
            n = Vec3::new(-n.x, -n.y, n.z);
        }
        let inv = n.length_squared().sqrt().recip();
        let n = if inv > 0.0 && inv.is_finite() { n * inv } else { Vec3::Z };
        let s = Vec3::X - n * n.x;
        let inv_s = s.length().recip();
        let s = if inv_s.is_finite() { s * inv_s } else { Vec3::Y };
        Frame { s, t: n.cross(s), n }
    }

    /// The frame `wo` sees and `wo`, `wi` in it; `None` where `wi` lies on different sides of the two
    /// normals (black there).
    #[inline]
    fn turn(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3) -> Option<(Frame, Vec3, Vec3)> {
        let f = self.frame(at, wo);
        let wi_p = f.to_local(wi);
        (wi.z * wi_p.z > 0.0).then(|| (f, f.to_local(wo), wi_p))
    }

    #[inline]
    fn shadowing(&self, n: Vec3, w: Vec3) -> f32 {
        if self.use_shadowing_function {
            shadow_terminator(n, w)
        } else {
            1.0
        }
    }
}

impl<M: FrameMap> Bsdf for Perturbed<M> {
    fn lobes(&self) -> Lobes {
        self.nested.lobes()
    }

    fn eval(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> Rgb {
        let Some((f, wo_p, wi_p)) = self.turn(at, wo, wi) else { return Rgb::ZERO };
        self.nested.eval(at, wo_p, wi_p, mask) * ((wi_p.z / wi.z).abs() * self.shadowing(f.n, wi))
    }

    fn pdf(&self, at: &ShadingPoint, wo: Vec3, wi: Vec3, mask: Lobes) -> f32 {
        self.turn(at, wo, wi).map_or(0.0, |(_, wo_p, wi_p)| self.nested.pdf(at, wo_p, wi_p, mask))
    }

    fn sample(
        &self,
        at: &ShadingPoint,
        wo: Vec3,
        u_lobe: f32,
        u: Vec2,
        mask: Lobes,
        mode: Transport,
    ) -> Option<BsdfSample> {
        let f = self.frame(at, wo);
        let wo_p = f.to_local(wo);
        let s = self.nested.sample(at, wo_p, u_lobe, u, mask, mode)?;
        let wi = f.to_world(s.wi);
        if wi.z * s.wi.z <= 0.0 {
            return None;
        }
        let scale = match mode {
            Transport::Radiance => self.shadowing(f.n, wi),
            Transport::Importance => {
                // The adjoint is black where `wo` (its `wi`) is on different sides of the two normals.
                let adjoint = (wo_p.z * wi.z) / (wo.z * s.wi.z);
                if !(adjoint.is_finite() && adjoint > 0.0) {
                    return None;
                }
                adjoint * self.shadowing(f.n, wo)
            }
        };
        Some(BsdfSample { wi, weight: s.weight * scale, ..s })
    }
}

/// The parameters both adapters read besides their own.
pub(crate) const PARAMS: [&str; 2] = ["flip_invalid_normals", "use_shadowing_function"];

/// Reads the nested BSDF and the two corrections of a `normalmap` or `bumpmap`, around `map`.
pub(crate) fn read<'a, 'i, M: FrameMap>(
    p: &Props<'_, 'a, 'i>,
    nested: &mut super::Nested<'_, 'a, 'i>,
    map: M,
) -> Result<Arc<dyn Bsdf>> {
    let nested = super::one_nested(p, nested)?;
    let flip_invalid_normals = p.bool_or("flip_invalid_normals", true)?;
    let use_shadowing_function = p.bool_or("use_shadowing_function", true)?;
    p.ctx.textures.need_uv();
    Ok(Arc::new(Perturbed { map, nested, flip_invalid_normals, use_shadowing_function }))
}
