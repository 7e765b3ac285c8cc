//! Single-ray queries, with the one API difference between Embree 3 and Embree 4 (the intersect context
//! against the arguments struct), and the test of which rays Embree may be given at all ([`embree_valid`]),
//! which the packet queries apply lane by lane.

use super::sys;
use crate::geometry::Ray;

/// A single ray and its hit, with the room after the hit that Embree 4.3+ may write (see [`sys::RayHitSlot`]).
pub type RayHit1 = sys::RayHitSlot<sys::RTCRayHit, 1>;

/// `rtcIntersect1` with an intersect context initialised on this thread's stack.
#[cfg(not(embree4))]
pub fn intersect1(scene: sys::RTCScene, slot: &mut RayHit1) {
    let mut ctx = sys::rtcInitIntersectContext();
    // SAFETY: the scene is committed and alive (the caller holds a &CommittedScene); `ctx` and the ray-hit are
    // exclusive, aligned (RTCRayHit is repr(align(16)), first in the repr(C) slot) and live for the call.
    unsafe { sys::rtcIntersect1(scene, &mut ctx, &mut slot.rayhit) };
}

/// `rtcOccluded1` with an intersect context initialised on this thread's stack.
#[cfg(not(embree4))]
pub fn occluded1(scene: sys::RTCScene, ray: &mut sys::RTCRay) {
    let mut ctx = sys::rtcInitIntersectContext();
    // SAFETY: as for `intersect1`.
    unsafe { sys::rtcOccluded1(scene, &mut ctx, ray) };
}

/// `rtcIntersect1` with arguments initialised on this thread's stack (Embree supplies the default ray
/// query context when none is given).
#[cfg(embree4)]
pub fn intersect1(scene: sys::RTCScene, slot: &mut RayHit1) {
    let mut args = sys::intersect_arguments();
    // SAFETY: the scene is committed and alive (the caller holds a &CommittedScene); `args` and the ray-hit
    // are exclusive, aligned and live for the call, and the slot has room for the words Embree 4.3+ writes
    // past the hit.
    unsafe { sys::rtcIntersect1(scene, &mut slot.rayhit, &mut args) };
}

/// `rtcOccluded1` with arguments initialised on this thread's stack.
#[cfg(embree4)]
pub fn occluded1(scene: sys::RTCScene, ray: &mut sys::RTCRay) {
    let mut args = sys::occluded_arguments();
    // SAFETY: as for `intersect1` (an occlusion query writes only the ray's `tfar`).
    unsafe { sys::rtcOccluded1(scene, ray, &mut args) };
}

/// Embree's `FLT_LARGE` (common/math/constants.h): it asserts that every ray component lies below this.
const EMBREE_FLT_LARGE: f32 = 1.844e18;

/// Shortest direction (largest component) Embree is given: below it the kernels' reciprocals and ray
/// parameters overflow, and a hit's `t` can come back NaN, which Embree's next traversal aborts on.
const EMBREE_MIN_DIRECTION: f32 = 1e-30;

/// A valid ray whose origin and direction Embree accepts (its `RayK::valid()`, which aborts otherwise);
/// a direction shorter than [`EMBREE_MIN_DIRECTION`] (a segment between two points closer than that)
/// hits nothing.
pub(super) fn embree_valid(ray: &Ray) -> bool {
    let d = ray.d.abs().max_element();
    ray.is_valid()
        && ray.o.abs().max_element() < EMBREE_FLT_LARGE
        && (EMBREE_MIN_DIRECTION..EMBREE_FLT_LARGE).contains(&d)
}
