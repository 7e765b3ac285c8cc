//! Embree scenes: an editable [`Scene`] that a commit turns into the queryable [`CommittedScene`].

use super::device::Device;
use super::query::embree_valid;
use super::sys;
use super::sys::RTC_INVALID_GEOMETRY_ID;
use super::{empty, filter, sphere};
use crate::accel::{AccelError, BuildQuality, RayQuery};
use crate::geometry::{Aabb, Hit, Quad, Ray, Sphere, TriangleMesh, NO_INSTANCE};
use glam::{Affine3A, Vec3};
use std::ffi::c_void;
use std::sync::Arc;

/// Vertex stride in bytes: a float3 padded to 16, so every vertex (the last one included) can be read
/// with one 16-byte SSE load, as Embree requires of vertex buffers.
const VERTEX_STRIDE: usize = 16;

/// Bounds, closest-hit and occlusion callbacks of a user geometry.
type UserCallbacks = (sys::RTCBoundsFunction, sys::RTCIntersectFunctionN, sys::RTCOccludedFunctionN);

/// Owns a geometry handle until it is attached (the scene then holds its own reference).
struct GeometryHandle(sys::RTCGeometry);

impl GeometryHandle {
    fn new(device: &Device, kind: sys::RTCGeometryType) -> Result<Self, AccelError> {
        // SAFETY: the device is live for the duration of the call.
        let raw = unsafe { sys::rtcNewGeometry(device.raw(), kind) };
        device.check("creating a geometry")?;
        if raw.is_null() {
            return Err(AccelError::Embree("could not create a geometry".into()));
        }
        Ok(Self(raw))
    }

    /// Allocates a buffer of `count` items of `stride` bytes, owned by Embree, and fills it with `items`.
    fn fill<T: Copy>(
        &self,
        device: &Device,
        kind: sys::RTCBufferType,
        format: sys::RTCFormat,
        stride: usize,
        items: &[T],
    ) -> Result<(), AccelError> {
        debug_assert!(std::mem::size_of::<T>() == stride);
        // SAFETY: the geometry is live; Embree allocates `stride * items.len()` bytes (plus its own padding).
        let ptr = unsafe { sys::rtcSetNewGeometryBuffer(self.0, kind, 0, format, stride, items.len()) };
        device.check("allocating a geometry buffer")?;
        if ptr.is_null() {
            return Err(AccelError::Embree("could not allocate a geometry buffer".into()));
        }
        // SAFETY: the buffer holds `items.len()` items of `stride == size_of::<T>()` bytes, is at least 4-byte
        // aligned (Embree aligns to 16) like every T used here, and nothing else writes it before the commit.
        unsafe { std::slice::from_raw_parts_mut(ptr.cast::<T>(), items.len()) }.copy_from_slice(items);
        Ok(())
    }
}

impl GeometryHandle {
    /// Fills the padded vertex buffer and an index buffer of `N` indices per primitive.
    fn fill_indexed<const N: usize>(
        &self,
        device: &Device,
        vertices: &[[f32; 4]],
        index_format: sys::RTCFormat,
        indices: &[[u32; N]],
    ) -> Result<(), AccelError> {
        let (vertex, index) = (sys::RTC_BUFFER_TYPE_VERTEX, sys::RTC_BUFFER_TYPE_INDEX);
        self.fill(device, vertex, sys::RTC_FORMAT_FLOAT3, VERTEX_STRIDE, vertices)?;
        self.fill(device, index, index_format, 4 * N, indices)
    }
}

impl Drop for GeometryHandle {
    fn drop(&mut self) {
        // SAFETY: we own one reference to the live geometry; an attached scene keeps its own.
        unsafe { sys::rtcReleaseGeometry(self.0) };
    }
}

fn padded(p: Vec3) -> [f32; 4] {
    [p.x, p.y, p.z, 0.0]
}

/// The handle and the data the callbacks point into, shared by both typestates.
struct SceneInner {
    raw: sys::RTCScene,
    /// User data of the sphere geometries; freed only after the scene is released.
    #[allow(clippy::vec_box, reason = "each sphere's address is a callback's user pointer and must not move")]
    spheres: Vec<Box<Sphere>>,
    /// User data of the mesh filters (see [`filter`]); freed only after the scene is released.
    #[allow(clippy::vec_box, reason = "each mesh's address is a filter's user pointer and must not move")]
    filtered_meshes: Vec<Box<TriangleMesh>>,
    /// User data of the empty user geometries (see [`empty`]); freed only after the scene is released.
    #[allow(clippy::vec_box, reason = "each box's address is a callback's user pointer and must not move")]
    empty_boxes: Vec<Box<Aabb>>,
    /// By geometry ID: true for parallelograms attached as two triangles, whose hits are mapped back (in a
    /// scene with instances, also those of the instanced scenes, whose geometry IDs are distinct).
    quads: Vec<bool>,
    /// The scenes instanced here; freed only after this scene is released.
    instanced: Vec<Arc<CommittedScene>>,
    /// Geometry ID of the first instance; instances take consecutive IDs from it.
    instance_base: u32,
    /// Instances attached.
    instance_count: u32,
    /// Build quality of the scene and of each geometry attached after it was set.
    quality: BuildQuality,
    /// Dropped last: the device outlives the scene.
    device: Device,
}

impl Drop for SceneInner {
    fn drop(&mut self) {
        // SAFETY: `raw` is a live scene we own; the sphere data and the device are dropped after this call.
        unsafe { sys::rtcReleaseScene(self.raw) };
    }
}

/// An editable scene: geometries can be attached, but it cannot be queried until committed.
pub struct Scene {
    inner: SceneInner,
}

impl Scene {
    /// A new empty scene on `device` with medium build quality (see [`Scene::set_build_quality`]).
    ///
    /// Embree's robust mode (`RTC_SCENE_FLAG_ROBUST`) is off: it cost 1.4x on the dragon scene's own rays,
    /// and the stress suite's leak and self-intersection bounds hold without it, since spawned rays are
    /// offset beyond the error of Embree's own tests (see `geometry::foreign_test_error`).
    pub fn new(device: &Device) -> Result<Self, AccelError> {
        // SAFETY: the device is live.
        let raw = unsafe { sys::rtcNewScene(device.raw()) };
        device.check("creating a scene")?;
        if raw.is_null() {
            return Err(AccelError::Embree("could not create a scene".into()));
        }
        let inner = SceneInner {
            raw,
            spheres: Vec::new(),
            filtered_meshes: Vec::new(),
            empty_boxes: Vec::new(),
            quads: Vec::new(),
            instanced: Vec::new(),
            instance_base: 0,
            instance_count: 0,
            quality: BuildQuality::Medium,
            device: device.clone(),
        };
        Ok(Self { inner })
    }

    /// Sets the build quality of the scene and of the geometries attached from now on (Embree uses the
    /// latter only in the two-level structure of a low-quality scene).
    pub fn set_build_quality(&mut self, quality: BuildQuality) -> Result<(), AccelError> {
        self.inner.quality = quality;
        // SAFETY: the scene is live and not yet committed.
        unsafe { sys::rtcSetSceneBuildQuality(self.inner.raw, rtc_quality(quality)) };
        self.inner.device.check("setting the build quality")
    }

    fn attach(&mut self, geometry: GeometryHandle, id: u32) -> Result<(), AccelError> {
        debug_assert!(id != RTC_INVALID_GEOMETRY_ID);
        // SAFETY: scene and geometry are live; `id` is unused in this scene (one id per shape index).
        unsafe {
            sys::rtcSetGeometryBuildQuality(geometry.0, rtc_quality(self.inner.quality));
            sys::rtcCommitGeometry(geometry.0);
            sys::rtcAttachGeometryByID(self.inner.raw, geometry.0, id);
        }
        self.inner.device.check(&format!("attaching shape {id}"))
    }

    /// Attaches `mesh` as triangle geometry with geometry ID `id`; a filter re-checks Embree's candidate
    /// hits with the shared watertight test (see [`filter`]), which meshes with extreme slivers need.
    pub fn attach_mesh(&mut self, id: u32, mesh: &TriangleMesh) -> Result<(), AccelError> {
        self.attach_mesh_with(id, mesh, true)
    }

    /// Attaches `mesh` with Embree's own triangle test only (rays spawned on triangles conditioned worse
    /// than [`crate::geometry::CONDITION_LIMIT`] may re-hit them).
    pub fn attach_mesh_unfiltered(&mut self, id: u32, mesh: &TriangleMesh) -> Result<(), AccelError> {
        self.attach_mesh_with(id, mesh, false)
    }

    fn attach_mesh_with(&mut self, id: u32, mesh: &TriangleMesh, filtered: bool) -> Result<(), AccelError> {
        if mesh.indices.is_empty() {
            return Ok(());
        }
        let n = mesh.positions.len();
        if let Some(t) = mesh.indices.iter().position(|t| t.iter().any(|&i| i as usize >= n)) {
            return Err(AccelError::Embree(format!("shape {id}: triangle {t} indexes past the {n} vertices")));
        }
        let device = self.inner.device.clone();
        let g = GeometryHandle::new(&device, sys::RTC_GEOMETRY_TYPE_TRIANGLE)?;
        let vertices: Vec<[f32; 4]> = mesh.positions.iter().map(|&p| padded(p)).collect();
        g.fill_indexed(&device, &vertices, sys::RTC_FORMAT_UINT3, &mesh.indices)?;
        if !filtered {
            return self.attach(g, id);
        }
        let data = Box::new(mesh.clone());
        let user = &*data as *const TriangleMesh as *mut c_void;
        // SAFETY: the geometry is live; `user` points to the boxed mesh, which `filtered_meshes` keeps at a
        // fixed heap address until after the scene (and with it the geometry) is released.
        unsafe {
            sys::rtcSetGeometryUserData(g.0, user);
            sys::rtcSetGeometryIntersectFilterFunction(g.0, Some(filter::triangle_filter));
            sys::rtcSetGeometryOccludedFilterFunction(g.0, Some(filter::triangle_filter));
        }
        self.inner.filtered_meshes.push(data);
        self.attach(g, id)
    }

    /// Attaches the parallelogram `quad` with geometry ID `id`, as the two triangles Embree's own quad
    /// geometry would split it into, `(p0, p1, p3)` and `(p2, p3, p1)`: Embree keeps one BVH per primitive
    /// type and traverses each for every ray, so quads among triangle meshes and spheres would cost a third
    /// traversal (measured: 2.5-2.8 against 4.9-5.1 Mrays/s on a Cornell box of quads, a cube and three
    /// spheres). Hits are reported in the parallelogram's coordinates, as for every backend.
    pub fn attach_quad(&mut self, id: u32, quad: &Quad) -> Result<(), AccelError> {
        let device = self.inner.device.clone();
        let g = GeometryHandle::new(&device, sys::RTC_GEOMETRY_TYPE_TRIANGLE)?;
        let vertices = quad.corners().map(padded);
        g.fill_indexed(&device, &vertices, sys::RTC_FORMAT_UINT3, &[[0u32, 1, 3], [2, 3, 1]])?;
        let slot = id as usize;
        if self.inner.quads.len() <= slot {
            self.inner.quads.resize(slot + 1, false);
        }
        self.inner.quads[slot] = true;
        self.attach(g, id)
    }

    /// A one-primitive user geometry whose callbacks receive `user`.
    ///
    /// # Safety
    /// `user` must point to data the callbacks can read, kept at a fixed address until after the scene (and
    /// with it the geometry) is released.
    unsafe fn new_user_geometry(
        &self,
        user: *mut c_void,
        callbacks: UserCallbacks,
    ) -> Result<GeometryHandle, AccelError> {
        let g = GeometryHandle::new(&self.inner.device, sys::RTC_GEOMETRY_TYPE_USER)?;
        let (bounds, intersect, occluded) = callbacks;
        // SAFETY: the geometry is live; the caller keeps `user` valid for as long as the geometry.
        unsafe {
            sys::rtcSetGeometryUserPrimitiveCount(g.0, 1);
            sys::rtcSetGeometryUserData(g.0, user);
            sys::rtcSetGeometryBoundsFunction(g.0, bounds, std::ptr::null_mut());
            sys::rtcSetGeometryIntersectFunction(g.0, intersect);
            sys::rtcSetGeometryOccludedFunction(g.0, occluded);
        }
        Ok(g)
    }

    /// Attaches `sphere` as one-primitive user geometry with geometry ID `id`.
    pub fn attach_sphere(&mut self, id: u32, sphere: Sphere) -> Result<(), AccelError> {
        let data = Box::new(sphere);
        let callbacks = (Some(sphere::bounds as _), Some(sphere::intersect as _), Some(sphere::occluded as _));
        // SAFETY: `user` is the boxed sphere, which `self.inner.spheres` keeps at a fixed heap address until
        // after the scene is released.
        let g = unsafe { self.new_user_geometry(&*data as *const Sphere as *mut c_void, callbacks)? };
        self.inner.spheres.push(data);
        self.attach(g, id)
    }

    /// Attaches, with geometry ID `id`, a one-primitive user geometry covering `bounds` that never reports
    /// a hit (see [`empty`]).
    pub fn attach_empty_user(&mut self, id: u32, bounds: Aabb) -> Result<(), AccelError> {
        let data = Box::new(bounds);
        let callbacks = (Some(empty::bounds as _), Some(empty::intersect as _), Some(empty::occluded as _));
        // SAFETY: `user` is the boxed box, which `self.inner.empty_boxes` keeps at a fixed heap address until
        // after the scene is released.
        let g = unsafe { self.new_user_geometry(&*data as *const Aabb as *mut c_void, callbacks)? };
        self.inner.empty_boxes.push(data);
        self.attach(g, id)
    }

    /// Attaches an instance of the committed scene `group`, placed by `to_world`, with geometry ID `id`.
    /// Instances take consecutive IDs (the first one's is the base), and a hit in one reports its index
    /// among them ([`Hit::instance`]); `group`'s geometry IDs must differ from this scene's.
    pub fn attach_instance(
        &mut self,
        id: u32,
        group: &Arc<CommittedScene>,
        to_world: &Affine3A,
    ) -> Result<(), AccelError> {
        if self.inner.instance_count == 0 {
            self.inner.instance_base = id;
        }
        if id != self.inner.instance_base.wrapping_add(self.inner.instance_count) {
            return Err(AccelError::Embree(format!("instance geometry ID {id} does not follow the previous one")));
        }
        let device = self.inner.device.clone();
        let g = GeometryHandle::new(&device, sys::RTC_GEOMETRY_TYPE_INSTANCE)?;
        let m = to_world.matrix3;
        let t = to_world.translation;
        // RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR: the three columns of the linear part, then the translation.
        let xfm: [f32; 12] = [
            m.x_axis.x, m.x_axis.y, m.x_axis.z, m.y_axis.x, m.y_axis.y, m.y_axis.z, m.z_axis.x, m.z_axis.y, m.z_axis.z,
            t.x, t.y, t.z,
        ];
        // SAFETY: the geometry is live and the instanced scene committed; `self.inner.instanced` keeps that
        // scene alive until after this scene is released; Embree copies the 12 floats of `xfm` during the call.
        unsafe {
            sys::rtcSetGeometryInstancedScene(g.0, group.inner.raw);
            sys::rtcSetGeometryTransform(g.0, 0, sys::RTC_FORMAT_FLOAT3X4_COLUMN_MAJOR, xfm.as_ptr().cast());
            sys::rtcCommitGeometry(g.0);
            sys::rtcAttachGeometryByID(self.inner.raw, g.0, id);
        }
        self.inner.device.check(&format!("attaching instance {id}"))?;
        for (i, _) in group.inner.quads.iter().enumerate().filter(|(_, q)| **q) {
            if self.inner.quads.len() <= i {
                self.inner.quads.resize(i + 1, false);
            }
            self.inner.quads[i] = true;
        }
        if !self.inner.instanced.iter().any(|s| Arc::ptr_eq(s, group)) {
            self.inner.instanced.push(group.clone());
        }
        self.inner.instance_count += 1;
        Ok(())
    }

    /// Builds the BVH; the committed scene can be queried but no longer edited.
    pub fn commit(self) -> Result<CommittedScene, AccelError> {
        // SAFETY: the scene is live, and no query can run on it yet (queries need a CommittedScene).
        unsafe { sys::rtcCommitScene(self.inner.raw) };
        self.inner.device.check("committing the scene")?;
        let packet_width = self.inner.device.native_packet_width();
        Ok(CommittedScene { inner: self.inner, packet_width })
    }
}

/// A committed, immutable scene: the only type that can be queried.
pub struct CommittedScene {
    inner: SceneInner,
    /// The widest packet the CPU runs natively (16 with AVX-512, 8 with AVX2, else 4).
    packet_width: usize,
}

// SAFETY: Embree scene handles are not tied to a thread, and the sphere and mesh data is owned and immutable.
unsafe impl Send for CommittedScene {}
// SAFETY: rtcIntersect1/rtcOccluded1 on a committed scene are thread-safe (Embree API, "Scene Object");
// `&self` allows no edits, the callbacks only read the spheres and meshes, and the device's error log is a Mutex.
unsafe impl Sync for CommittedScene {}

impl CommittedScene {
    /// The build quality the BVH was built with.
    pub fn build_quality(&self) -> BuildQuality {
        self.inner.quality
    }

    /// User geometries attached: the spheres and any empty one, with those of the instanced scenes.
    pub fn user_geometries(&self) -> usize {
        let own = self.inner.spheres.len() + self.inner.empty_boxes.len();
        own + self.inner.instanced.iter().map(|s| s.user_geometries()).sum::<usize>()
    }

    /// The closest hit on `(0, t_max)`; `None` for invalid rays (non-finite or zero direction), which
    /// Embree must never see.
    pub fn intersect(&self, ray: &Ray, t_max: f32) -> Option<Hit> {
        if !embree_valid(ray) || t_max.is_nan() || t_max <= 0.0 {
            return None;
        }
        let mut slot = super::query::RayHit1::new(sys::RTCRayHit { ray: rtc_ray(ray, t_max), hit: rtc_hit() });
        super::query::intersect1(self.inner.raw, &mut slot);
        let rh = slot.rayhit;
        let h = rh.hit;
        (h.geomID != RTC_INVALID_GEOMETRY_ID).then(|| {
            self.hit(Hit { t: rh.ray.tfar, shape: h.geomID, prim: h.primID, u: h.u, v: h.v, instance: h.instID[0] })
        })
    }

    /// The hit as Embree reported it (`instance` holding `instID[0]`), with the instance's geometry ID
    /// turned into its index and a parallelogram's triangle barycentrics turned into its coordinates:
    /// `(p0, p1, p3)` spans `p0 + u e_u + v e_v` directly, `(p2, p3, p1)` from the opposite corner.
    #[inline]
    pub(super) fn hit(&self, raw: Hit) -> Hit {
        let instance = if raw.instance == RTC_INVALID_GEOMETRY_ID {
            NO_INSTANCE
        } else {
            raw.instance.wrapping_sub(self.inner.instance_base)
        };
        if !self.inner.quads.get(raw.shape as usize).copied().unwrap_or(false) {
            return Hit { instance, ..raw };
        }
        let (u, v) = if raw.prim == 0 { (raw.u, raw.v) } else { (1.0 - raw.u, 1.0 - raw.v) };
        Hit { prim: 0, u, v, instance, ..raw }
    }

    /// The widest packet query worth making: the CPU's native width.
    pub fn packet_width(&self) -> usize {
        self.packet_width
    }

    /// Closest hits of up to [`CommittedScene::packet_width`] queries in one packet query (one query alone
    /// goes through `rtcIntersect1`).
    pub fn intersect_packet(&self, queries: &[RayQuery], hits: &mut [Option<Hit>]) {
        debug_assert!(queries.len() <= self.packet_width);
        if let ([q], [h]) = (queries, &mut *hits) {
            *h = self.intersect(&q.ray, q.t_max);
        } else {
            super::packet::intersect(self.inner.raw, queries, hits);
            for h in hits.iter_mut().flatten() {
                *h = self.hit(*h);
            }
        }
    }

    /// Occlusion of up to [`CommittedScene::packet_width`] queries in one packet query.
    pub fn occluded_packet(&self, queries: &[RayQuery], occluded: &mut [bool]) {
        debug_assert!(queries.len() <= self.packet_width);
        if let ([q], [o]) = (queries, &mut *occluded) {
            *o = self.occluded(&q.ray, q.t_max);
        } else {
            super::packet::occluded(self.inner.raw, queries, occluded);
        }
    }

    /// True when anything lies on `(0, t_max)`; false for invalid rays.
    pub fn occluded(&self, ray: &Ray, t_max: f32) -> bool {
        if !embree_valid(ray) || t_max.is_nan() || t_max <= 0.0 {
            return false;
        }
        let mut r = rtc_ray(ray, t_max);
        super::query::occluded1(self.inner.raw, &mut r);
        r.tfar == f32::NEG_INFINITY
    }
}

fn rtc_quality(q: BuildQuality) -> sys::RTCBuildQuality {
    match q {
        BuildQuality::Low => sys::RTC_BUILD_QUALITY_LOW,
        BuildQuality::Medium => sys::RTC_BUILD_QUALITY_MEDIUM,
        BuildQuality::High => sys::RTC_BUILD_QUALITY_HIGH,
    }
}

fn rtc_ray(ray: &Ray, t_max: f32) -> sys::RTCRay {
    sys::RTCRay {
        org_x: ray.o.x,
        org_y: ray.o.y,
        org_z: ray.o.z,
        tnear: 0.0,
        dir_x: ray.d.x,
        dir_y: ray.d.y,
        dir_z: ray.d.z,
        time: 0.0,
        tfar: t_max,
        mask: u32::MAX,
        ..Default::default()
    }
}

fn rtc_hit() -> sys::RTCHit {
    sys::RTCHit {
        geomID: RTC_INVALID_GEOMETRY_ID,
        primID: RTC_INVALID_GEOMETRY_ID,
        instID: [RTC_INVALID_GEOMETRY_ID; sys::RTC_MAX_INSTANCE_LEVEL_COUNT as usize],
        ..Default::default()
    }
}
