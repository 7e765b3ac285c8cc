//! Single-ray queries, with the one API difference between Embree 3 and Embree 4.
//!
//! The Embree 4 path (`cfg(embree4)`) follows the Embree 4 documentation but is compile-untested here:
//! Debian 12 ships only Embree 3.

use embree_sys as sys;

/// `rtcIntersect1` with an intersect context initialised on this thread's stack.
#[cfg(not(embree4))]
pub fn intersect1(scene: sys::RTCScene, rayhit: &mut sys::RTCRayHit) {
    let mut ctx = sys::rtcInitIntersectContext();
    // SAFETY: the scene is committed and alive (the caller holds a &CommittedScene); `ctx` and `rayhit` are
    // exclusive, aligned (RTCRayHit is repr(align(16))) and live for the call.
    unsafe { sys::rtcIntersect1(scene, &mut ctx, rayhit) };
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
pub fn intersect1(scene: sys::RTCScene, rayhit: &mut sys::RTCRayHit) {
    let mut args = sys::rtcInitIntersectArguments();
    // SAFETY: the scene is committed and alive (the caller holds a &CommittedScene); `args` and `rayhit` are
    // exclusive, aligned and live for the call.
    unsafe { sys::rtcIntersect1(scene, rayhit, &mut args) };
}

/// `rtcOccluded1` with arguments initialised on this thread's stack.
#[cfg(embree4)]
pub fn occluded1(scene: sys::RTCScene, ray: &mut sys::RTCRay) {
    let mut args = sys::rtcInitOccludedArguments();
    // SAFETY: as for `intersect1`.
    unsafe { sys::rtcOccluded1(scene, ray, &mut args) };
}
