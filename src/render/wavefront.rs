//! The batched render loop (pbrt-v4's wavefront integrator; Mitsuba 3's LLVM variants work this way too):
//! a batch of camera samples advances wave by wave, each wave tracing the closest-hit queries of every
//! live walker, shading them, then tracing the shadow rays the shading asked for. The buffers live in one
//! [`Wavefront`] per worker thread (`PerWorker`), made once per render and reused for every batch, tile
//! and pass the thread runs; a batch clears what it uses, so no batch sees another's data and the image
//! does not depend on which thread ran a tile. Queries reach the backend packet by packet in Embree's
//! structure-of-arrays packets; a walker's state stays one struct, since shading reads all of one walker
//! at a time.
//!
//! Packets are formed from groups: the samples of one 4x4 pixel block at one sample index, so that
//! neighbouring lanes hold neighbouring pixels (coherent camera rays, shadow rays from nearby points to
//! the same light). A wave's queries of one group are bundled per [`Walker::role`], in the order the
//! group's walkers made them. What a packet holds is then decided by its group alone, never by the batch
//! around it, so the image is bit-identical for any batch size and thread count even where a backend's
//! packet answers differ from its single-ray ones (ties between coincident primitives).

use super::{commit_sample, RenderOptions, RenderStats};
use crate::accel::RayQuery;
use crate::color::Rgb;
use crate::film::FilmTile;
use crate::geometry::Hit;
use crate::render::integrator::{Integrator, Shading, ShadowRay, Walker};
use crate::sampler::SampleStream;
use crate::scene::render_scene::RenderScene;
use glam::Vec2;
use std::sync::Mutex;

/// Edge of the pixel blocks whose samples form a packet group.
pub const BLOCK: u32 = 4;

/// Which queries go to the backend in packets; the others go one by one.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct PacketPolicy {
    /// Camera rays (the first wave).
    pub camera: bool,
    /// Closest-hit queries after the first wave.
    pub bounce: bool,
    /// Shadow rays.
    pub shadow: bool,
    /// Most rays per packet (the backend's width when larger).
    pub width: usize,
}

/// Default most rays per packet. Measured side by side on the diffuse Cornell box (path tracer, 48 spp,
/// fastest of six alternating runs on a 2-core AVX-512 Xeon): no packets 3.09 s, 8-wide packets for camera
/// and shadow rays 3.04 s, 16-wide 3.87 s. The 16-wide kernels' AVX-512 instructions lower the core's
/// clock for the scalar shading around them, and capping Embree at AVX2 (`max_isa=avx2`) gained nothing.
pub const PACKET_WIDTH: usize = 8;

impl Default for PacketPolicy {
    /// Packets where lanes are coherent (camera and shadow rays); single queries for bounces.
    fn default() -> Self {
        Self { camera: true, bounce: false, shadow: true, width: PACKET_WIDTH }
    }
}

impl PacketPolicy {
    /// Every query one by one.
    pub const NONE: PacketPolicy = PacketPolicy { camera: false, bounce: false, shadow: false, width: 1 };
}

impl std::str::FromStr for PacketPolicy {
    type Err = String;
    /// `none`, or a comma list of `camera`, `bounce`, `shadow` and `width=N` (default [`PACKET_WIDTH`]).
    fn from_str(s: &str) -> Result<Self, String> {
        let mut p = PacketPolicy { width: PACKET_WIDTH, ..PacketPolicy::NONE };
        for kind in s.split(',').map(str::trim).filter(|k| !k.is_empty() && *k != "none") {
            match kind {
                "camera" => p.camera = true,
                "bounce" => p.bounce = true,
                "shadow" => p.shadow = true,
                _ if kind.starts_with("width=") => {
                    p.width = kind[6..]
                        .parse()
                        .ok()
                        .filter(|w| (1..=16).contains(w))
                        .ok_or_else(|| format!("--packets: {kind}: the width must be a number from 1 to 16"))?
                }
                _ => {
                    return Err(format!(
                        "--packets: unknown query kind '{kind}' (expected camera, bounce, shadow or none)"
                    ))
                }
            }
        }
        Ok(p)
    }
}

/// A walker and the sample it belongs to.
struct Entry<S> {
    slot: u32,
    walker: Walker<S>,
}

/// One wave's queries, reordered into packets.
#[derive(Default)]
struct Packets {
    /// Index of each packed query in the wave's list.
    order: Vec<u32>,
    /// The queries in packet order.
    queries: Vec<RayQuery>,
    /// Packet `k` is `queries[starts[k]..starts[k + 1]]`.
    starts: Vec<u32>,
    /// (group, role) of each query in the wave's order.
    keys: Vec<(u32, u8)>,
}

impl Packets {
    /// Bundles queries `0..n`: consecutive ones of the same group, split by role (stably), in chunks of at
    /// most `width`. `key(i)` is query `i`'s (group, role); groups must not decrease with `i`.
    fn build(&mut self, n: usize, width: usize, key: impl Fn(usize) -> (u32, u8), query: impl Fn(usize) -> RayQuery) {
        self.order.clear();
        self.queries.clear();
        self.starts.clear();
        self.keys.clear();
        self.keys.extend((0..n).map(&key));
        let keys = &self.keys;
        let mut a = 0;
        while a < n {
            let group = keys[a].0;
            let b = a + keys[a..].iter().take_while(|k| k.0 == group).count();
            let run = self.order.len();
            self.order.extend(a as u32..b as u32);
            if !keys[a..b].is_sorted_by_key(|k| k.1) {
                self.order[run..].sort_by_key(|&i| keys[i as usize].1);
            }
            let mut last_role = None;
            let mut len = 0;
            for &i in &self.order[run..] {
                let role = keys[i as usize].1;
                if last_role != Some(role) || len == width {
                    self.starts.push(self.queries.len() as u32);
                    (last_role, len) = (Some(role), 0);
                }
                self.queries.push(query(i as usize));
                len += 1;
            }
            a = b;
        }
        self.starts.push(self.queries.len() as u32);
    }

    /// Answers every query packet by packet through `query`, then writes answer `i` to `out[i]` (in the
    /// order the queries were given to [`Packets::build`]); `packed` holds the answers in packet order.
    fn trace<T: Copy + Default>(&self, packed: &mut Vec<T>, out: &mut Vec<T>, query: impl Fn(&[RayQuery], &mut [T])) {
        packed.clear();
        packed.resize(self.queries.len(), T::default());
        for w in self.starts.windows(2) {
            let r = w[0] as usize..w[1] as usize;
            query(&self.queries[r.clone()], &mut packed[r]);
        }
        out.clear();
        out.resize(self.queries.len(), T::default());
        for (&i, &a) in self.order.iter().zip(packed.iter()) {
            out[i as usize] = a;
        }
    }
}

/// The buffers of one worker thread.
pub struct Wavefront<S> {
    walkers: Vec<Entry<S>>,
    next: Vec<Entry<S>>,
    spawned: Vec<Walker<S>>,
    hits: Vec<Option<Hit>>,
    packed_hits: Vec<Option<Hit>>,
    shadows: Vec<ShadowRay>,
    shadow_slots: Vec<u32>,
    occluded: Vec<bool>,
    packed_occluded: Vec<bool>,
    packets: Packets,
    /// Per sample of the batch: its values (one RGB per group), its group and its pixel in the tile.
    values: Vec<Rgb>,
    slot_group: Vec<u32>,
    slot_pixel: Vec<(u32, u32)>,
    /// Per sample: where in its pixel it lies.
    slot_offset: Vec<Vec2>,
    /// Per sample: whether its camera ray hit a surface (the film's alpha).
    slot_covered: Vec<bool>,
}

impl<S> Default for Wavefront<S> {
    fn default() -> Self {
        Self {
            walkers: Vec::new(),
            next: Vec::new(),
            spawned: Vec::new(),
            hits: Vec::new(),
            packed_hits: Vec::new(),
            shadows: Vec::new(),
            shadow_slots: Vec::new(),
            occluded: Vec::new(),
            packed_occluded: Vec::new(),
            packets: Packets::default(),
            values: Vec::new(),
            slot_group: Vec::new(),
            slot_pixel: Vec::new(),
            slot_offset: Vec::new(),
            slot_covered: Vec::new(),
        }
    }
}

/// One [`Wavefront`] per worker thread of the pool a render runs on, indexed by
/// [`rayon::current_thread_index`].
pub(super) struct PerWorker<S>(Vec<Mutex<Wavefront<S>>>);

impl<S: Send> PerWorker<S> {
    /// Empty buffers for every thread of the current pool.
    pub(super) fn new() -> Self {
        Self((0..rayon::current_num_threads()).map(|_| Mutex::new(Wavefront::default())).collect())
    }

    /// Runs `f` with the calling thread's buffers. Each thread locks only its own, so the lock is never
    /// contended; a thread outside the pool, or one that re-enters while its buffers are in use (work
    /// stolen inside `f`), gets fresh ones.
    pub(super) fn with<R>(&self, f: impl FnOnce(&mut Wavefront<S>) -> R) -> R {
        let own = rayon::current_thread_index().and_then(|i| self.0.get(i)).and_then(|m| m.try_lock().ok());
        match own {
            Some(mut wavefront) => f(&mut wavefront),
            None => f(&mut Wavefront::default()),
        }
    }
}

/// A batch: samples `s0..s1` of every pixel of `tile`.
pub struct Batch<'a> {
    /// The film tile the samples go to.
    pub tile: &'a mut FilmTile,
    /// First sample index.
    pub s0: u32,
    /// End of the sample range.
    pub s1: u32,
}

impl<S: Send> Wavefront<S> {
    /// Renders one batch into its tile; returns what was counted.
    pub fn render<I: Integrator<State = S>>(
        &mut self,
        scene: &RenderScene,
        integrator: &I,
        opts: &RenderOptions,
        batch: Batch,
    ) -> RenderStats {
        let groups = integrator.groups();
        let mut counts = RenderStats::default();
        self.start(scene, integrator, opts, &batch);
        let width = scene.accel.packet_width().min(opts.packets.width).max(1);
        let policy = opts.packets;
        let mut wave = 0;
        while !self.walkers.is_empty() {
            let closest_width = if (wave == 0 && policy.camera) || (wave > 0 && policy.bounce) { width } else { 1 };
            self.trace_closest(scene, closest_width);
            if wave == 0 {
                // The first wave holds exactly the camera rays, one per sample, in slot order.
                self.slot_covered.clear();
                self.slot_covered.extend(self.hits.iter().map(Option::is_some));
            }
            counts.rays += self.walkers.len() as u64;
            self.shade(scene, integrator, groups);
            self.trace_shadows(scene, if policy.shadow { width } else { 1 }, groups);
            counts.rays += self.shadows.len() as u64;
            std::mem::swap(&mut self.walkers, &mut self.next);
            self.next.clear();
            wave += 1;
        }
        for (slot, (&pixel, &offset)) in self.slot_pixel.iter().zip(&self.slot_offset).enumerate() {
            let values = &mut self.values[slot * groups..(slot + 1) * groups];
            commit_sample(batch.tile, pixel, offset, values, self.slot_covered[slot], opts, &mut counts);
        }
        counts
    }

    /// Lays out the batch's samples, group by group, and starts their camera walkers.
    fn start<I: Integrator<State = S>>(
        &mut self,
        scene: &RenderScene,
        integrator: &I,
        opts: &RenderOptions,
        b: &Batch,
    ) {
        let groups = integrator.groups();
        let (tw, th) = (b.tile.w, b.tile.h);
        self.walkers.clear();
        self.slot_group.clear();
        self.slot_pixel.clear();
        self.slot_offset.clear();
        let mut group = 0;
        for s in b.s0..b.s1 {
            for by in (0..th).step_by(BLOCK as usize) {
                for bx in (0..tw).step_by(BLOCK as usize) {
                    for py in by..(by + BLOCK).min(th) {
                        for px in bx..(bx + BLOCK).min(tw) {
                            let slot = self.slot_pixel.len() as u32;
                            self.slot_group.push(group);
                            self.slot_pixel.push((px, py));
                            let (x, y) = (b.tile.x0 + px as i32, b.tile.y0 + py as i32);
                            let (walker, offset) = camera_walker(scene, integrator, opts, x, y, s);
                            self.slot_offset.push(offset);
                            self.walkers.push(Entry { slot, walker });
                        }
                    }
                    group += 1;
                }
            }
        }
        self.values.clear();
        self.values.resize(self.slot_pixel.len() * groups, Rgb::ZERO);
    }

    fn trace_closest(&mut self, scene: &RenderScene, width: usize) {
        let (walkers, groups) = (&self.walkers, &self.slot_group);
        let key = |i: usize| (groups[walkers[i].slot as usize], walkers[i].walker.role);
        self.packets.build(walkers.len(), width, key, |i| walkers[i].walker.query);
        let trace = |q: &[RayQuery], h: &mut [Option<Hit>]| scene.accel.intersect_packet(q, h);
        self.packets.trace(&mut self.packed_hits, &mut self.hits, trace);
    }

    /// Shades every walker in order; survivors and the walkers they start make the next wave.
    fn shade<I: Integrator<State = S>>(&mut self, scene: &RenderScene, integrator: &I, groups: usize) {
        self.shadows.clear();
        self.shadow_slots.clear();
        for (mut e, hit) in self.walkers.drain(..).zip(&self.hits) {
            let its = hit.map(|h| scene.intersection(&e.walker.query.ray, &h));
            let slot = e.slot as usize;
            let values = &mut self.values[slot * groups..(slot + 1) * groups];
            let mut out = Shading::new(scene, values, &mut self.shadows, &mut self.spawned);
            let alive = integrator.shade(&mut e.walker, its, &mut out);
            let slot = e.slot;
            self.shadow_slots.resize(self.shadows.len(), slot);
            if alive {
                self.next.push(e);
            }
            self.next.extend(self.spawned.drain(..).map(|walker| Entry { slot, walker }));
        }
    }

    /// Traces the wave's shadow rays and adds the contributions of those that arrive, in order.
    fn trace_shadows(&mut self, scene: &RenderScene, width: usize, groups: usize) {
        let (shadows, slots, slot_group) = (&self.shadows, &self.shadow_slots, &self.slot_group);
        let key = |i: usize| (slot_group[slots[i] as usize], shadows[i].role);
        self.packets.build(shadows.len(), width, key, |i| shadows[i].query);
        let trace = |q: &[RayQuery], o: &mut [bool]| scene.accel.occluded_packet(q, o);
        self.packets.trace(&mut self.packed_occluded, &mut self.occluded, trace);
        for ((s, &slot), &blocked) in shadows.iter().zip(slots).zip(&self.occluded) {
            if !blocked {
                self.values[slot as usize * groups + s.group as usize] += s.value;
            }
        }
    }
}

/// The camera walker of sample `s` of pixel `(x, y)` of the crop window (beyond it in the film's sample
/// border), and where in the pixel the sample lies.
fn camera_walker<I: Integrator>(
    scene: &RenderScene,
    integrator: &I,
    opts: &RenderOptions,
    x: i32,
    y: i32,
    s: u32,
) -> (Walker<I::State>, Vec2) {
    let camera = &scene.camera;
    let crop = camera.crop;
    // Pixels are numbered on the full film, so a crop window renders exactly the pixels of a full render;
    // pixels of the sample border beyond the film are numbered after the film's.
    let (fx, fy) = (crop.x as i64 + x as i64, crop.y as i64 + y as i64);
    let (w, h) = (camera.width as i64, camera.height as i64);
    let pixel = if (0..w).contains(&fx) && (0..h).contains(&fy) {
        (fy * w + fx) as u64
    } else {
        let b = camera.sample_border as i64;
        (w * h + (fy + b) * (w + 2 * b) + fx + b) as u64
    };
    let mut rng = SampleStream::with_kind(camera.sampler, camera.seed, pixel, s as u64);
    let offset = if opts.antialias { rng.next_2d() } else { Vec2::splat(0.5) };
    let film = Vec2::new(fx as f32, fy as f32) + offset;
    let lens = if camera.uses_lens() { rng.next_2d() } else { Vec2::ZERO };
    let (ray, t_max) = camera.ray(film, lens);
    (integrator.start(RayQuery::new(ray, t_max), rng.child(u64::MAX)), offset)
}
