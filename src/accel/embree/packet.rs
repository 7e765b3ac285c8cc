//! Packet queries: `rtcIntersect4/8/16` and `rtcOccluded4/8/16` over a slice of queries, with the one
//! API difference between Embree 3 and Embree 4 (the intersect context against the arguments struct).
//!
//! A packet of `n` queries goes to the smallest packet type that holds it; lanes past `n`, and lanes whose
//! ray Embree must not see (see [`super::query::embree_valid`]), are inactive and answer no hit. Hits carry
//! Embree's raw `instID[0]` in [`Hit::instance`], which the scene turns into the instance's index.

use super::query::embree_valid;
use super::sys;
use super::sys::RTC_INVALID_GEOMETRY_ID;
use crate::accel::RayQuery;
use crate::geometry::Hit;

/// A valid mask aligned like the packet it masks (Embree loads it as one vector).
#[repr(C, align(64))]
struct Valid<const N: usize>([i32; N]);

/// Writes query `$q` into lane `$i` of the SOA ray `$r` (`tnear` 0, every mask bit) and marks the lane
/// valid in `$valid` when Embree may see the ray.
macro_rules! set_lane {
    ($r:expr, $valid:expr, $i:expr, $q:expr) => {
        let (r, q) = (&mut $r, $q);
        (r.org_x[$i], r.org_y[$i], r.org_z[$i]) = (q.ray.o.x, q.ray.o.y, q.ray.o.z);
        (r.dir_x[$i], r.dir_y[$i], r.dir_z[$i]) = (q.ray.d.x, q.ray.d.y, q.ray.d.z);
        (r.tnear[$i], r.tfar[$i], r.mask[$i]) = (0.0, q.t_max, u32::MAX);
        if embree_valid(&q.ray) && q.t_max > 0.0 {
            $valid.0[$i] = -1;
        }
    };
}

/// One packet width: its ray-hit and ray types and Embree's two queries for them.
macro_rules! packet_width {
    ($n:literal, $intersect:ident, $occluded:ident, $rayhit:ident, $ray:ident, $rtc_intersect:ident, $rtc_occluded:ident) => {
        /// Closest hits of up to this many queries.
        pub(super) fn $intersect(scene: sys::RTCScene, queries: &[RayQuery], hits: &mut [Option<Hit>]) {
            debug_assert!(queries.len() <= $n && queries.len() == hits.len());
            let mut valid = Valid([0i32; $n]);
            let mut slot =
                sys::RayHitSlot::<_, $n>::new(sys::$rayhit { ray: Default::default(), hit: Default::default() });
            let rh = &mut slot.rayhit;
            for (i, q) in queries.iter().enumerate() {
                set_lane!(rh.ray, valid, i, q);
                rh.hit.geomID[i] = RTC_INVALID_GEOMETRY_ID;
                rh.hit.primID[i] = RTC_INVALID_GEOMETRY_ID;
                rh.hit.instID[0][i] = RTC_INVALID_GEOMETRY_ID;
            }
            #[cfg(not(embree4))]
            {
                let mut ctx = sys::rtcInitIntersectContext();
                // SAFETY: the scene is committed and alive (the caller holds a &CommittedScene); `valid` and `rh`
                // are exclusive, aligned as Embree loads them (`Valid` to 64 bytes, the ray-hit as its type, first
                // in the repr(C) slot) and live for the call.
                unsafe { sys::$rtc_intersect(valid.0.as_ptr(), scene, &mut ctx, rh) };
            }
            #[cfg(embree4)]
            {
                let mut args = sys::intersect_arguments();
                // SAFETY: as for Embree 3, with the arguments struct in place of the context; the slot has room for
                // the words Embree 4.3+ writes past the hit.
                unsafe { sys::$rtc_intersect(valid.0.as_ptr(), scene, rh, &mut args) };
            }
            for (i, out) in hits.iter_mut().enumerate() {
                let g = rh.hit.geomID[i];
                *out = (valid.0[i] != 0 && g != RTC_INVALID_GEOMETRY_ID).then(|| Hit {
                    t: rh.ray.tfar[i],
                    shape: g,
                    prim: rh.hit.primID[i],
                    u: rh.hit.u[i],
                    v: rh.hit.v[i],
                    instance: rh.hit.instID[0][i],
                });
            }
        }

        /// Occlusion of up to this many queries.
        pub(super) fn $occluded(scene: sys::RTCScene, queries: &[RayQuery], occluded: &mut [bool]) {
            debug_assert!(queries.len() <= $n && queries.len() == occluded.len());
            let mut valid = Valid([0i32; $n]);
            let mut r: sys::$ray = Default::default();
            for (i, q) in queries.iter().enumerate() {
                set_lane!(r, valid, i, q);
            }
            #[cfg(not(embree4))]
            {
                let mut ctx = sys::rtcInitIntersectContext();
                // SAFETY: as for the closest-hit packet.
                unsafe { sys::$rtc_occluded(valid.0.as_ptr(), scene, &mut ctx, &mut r) };
            }
            #[cfg(embree4)]
            {
                let mut args = sys::occluded_arguments();
                // SAFETY: as for the closest-hit packet.
                unsafe { sys::$rtc_occluded(valid.0.as_ptr(), scene, &mut r, &mut args) };
            }
            for (i, out) in occluded.iter_mut().enumerate() {
                *out = valid.0[i] != 0 && r.tfar[i] == f32::NEG_INFINITY;
            }
        }
    };
}

packet_width!(4, intersect4, occluded4, RTCRayHit4, RTCRay4, rtcIntersect4, rtcOccluded4);
packet_width!(8, intersect8, occluded8, RTCRayHit8, RTCRay8, rtcIntersect8, rtcOccluded8);
packet_width!(16, intersect16, occluded16, RTCRayHit16, RTCRay16, rtcIntersect16, rtcOccluded16);

/// Closest hits of up to 16 queries through the smallest packet that holds them.
pub(super) fn intersect(scene: sys::RTCScene, queries: &[RayQuery], hits: &mut [Option<Hit>]) {
    match queries.len() {
        0 => {}
        1..=4 => intersect4(scene, queries, hits),
        5..=8 => intersect8(scene, queries, hits),
        _ => intersect16(scene, queries, hits),
    }
}

/// Occlusion of up to 16 queries through the smallest packet that holds them.
pub(super) fn occluded(scene: sys::RTCScene, queries: &[RayQuery], occluded: &mut [bool]) {
    match queries.len() {
        0 => {}
        1..=4 => occluded4(scene, queries, occluded),
        5..=8 => occluded8(scene, queries, occluded),
        _ => occluded16(scene, queries, occluded),
    }
}
