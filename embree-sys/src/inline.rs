//! The headers' macros and `static inline` helpers that bindgen cannot bind, written out in Rust.

use crate::*;

/// `RTC_INVALID_GEOMETRY_ID`: `((unsigned int)-1)` in the headers.
pub const RTC_INVALID_GEOMETRY_ID: u32 = u32::MAX;

/// `rtcInitIntersectContext` (Embree 3): incoherent rays, no filter, empty instance stack.
#[cfg(not(embree4))]
pub fn rtcInitIntersectContext() -> RTCIntersectContext {
    RTCIntersectContext {
        flags: RTCIntersectContextFlags::RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT,
        filter: None,
        instID: [RTC_INVALID_GEOMETRY_ID; RTC_MAX_INSTANCE_LEVEL_COUNT as usize],
        ..Default::default()
    }
}

/// `rtcInitIntersectArguments` (Embree 4): incoherent rays, every feature, Embree's default context.
#[cfg(embree4)]
pub fn rtcInitIntersectArguments() -> RTCIntersectArguments {
    RTCIntersectArguments {
        flags: RTCRayQueryFlags::RTC_RAY_QUERY_FLAG_INCOHERENT,
        feature_mask: RTCFeatureFlags::RTC_FEATURE_FLAG_ALL,
        context: std::ptr::null_mut(),
        filter: None,
        intersect: None,
        ..Default::default()
    }
}

/// `rtcInitOccludedArguments` (Embree 4): incoherent rays, every feature, Embree's default context.
#[cfg(embree4)]
pub fn rtcInitOccludedArguments() -> RTCOccludedArguments {
    RTCOccludedArguments {
        flags: RTCRayQueryFlags::RTC_RAY_QUERY_FLAG_INCOHERENT,
        feature_mask: RTCFeatureFlags::RTC_FEATURE_FLAG_ALL,
        context: std::ptr::null_mut(),
        filter: None,
        occluded: None,
        ..Default::default()
    }
}

/// Field offsets, in 4-byte words times `N`, of the SOA ray packet `RTCRayN` (rtcore_ray.h).
pub mod ray_n {
    /// `org_x`; `org_y`, `org_z` follow.
    pub const ORG_X: usize = 0;
    /// `tnear`.
    pub const TNEAR: usize = 3;
    /// `dir_x`; `dir_y`, `dir_z` follow.
    pub const DIR_X: usize = 4;
    /// `tfar`.
    pub const TFAR: usize = 8;
    /// `mask`.
    pub const MASK: usize = 9;
    /// Offset of the `RTCHitN` inside an `RTCRayHitN` (`RTCRayHitN_HitN`).
    pub const HIT: usize = 12;
}

/// Field offsets, in 4-byte words times `N`, of the SOA hit packet `RTCHitN` (rtcore_ray.h).
pub mod hit_n {
    /// `Ng_x`; `Ng_y`, `Ng_z` follow.
    pub const NG_X: usize = 0;
    /// `u`.
    pub const U: usize = 3;
    /// `v`.
    pub const V: usize = 4;
    /// `primID`.
    pub const PRIM_ID: usize = 5;
    /// `geomID`.
    pub const GEOM_ID: usize = 6;
    /// `instID[0]`; level `l` is at `INST_ID + l`.
    pub const INST_ID: usize = 7;
}

/// Pointer to word `field * n + i` of an SOA packet (`RTCRayN_*` / `RTCHitN_*` accessors).
///
/// # Safety
/// `packet` must point to a live packet of `n` rays with at least `field + 1` fields, and `i < n`.
#[inline]
pub unsafe fn packet_word(packet: *mut u32, n: u32, field: usize, i: u32) -> *mut u32 {
    // SAFETY: the caller guarantees the packet holds `(field + 1) * n` words and `i < n`.
    unsafe { packet.add(field * n as usize + i as usize) }
}
