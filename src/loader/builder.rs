//! The state of one scene being built: its BSDFs and shape groups, each stored once however often it is
//! referenced, and its shapes, groups and instances.

use super::bsdf::build_bsdf;
use crate::bsdf::{Bsdf, Lambertian};
use crate::plugin::xml::{key, Ctx, Key};
use crate::plugin::{Obj, Result};
use crate::scene::desc::{GroupDesc, InstanceDesc, ShapeDesc};
use glam::Vec3;
use std::collections::{HashMap, HashSet};
use std::sync::Arc;

/// Collects BSDFs and shape groups so that one declared with an `id` is stored once however often it is
/// referenced, and the shapes, groups and instances of the scene.
pub(crate) struct Builder<'c, 'a, 'i> {
    /// The document.
    pub ctx: &'c Ctx<'a, 'i>,
    /// The BSDFs, in the order of [`crate::scene::desc::SceneDesc::bsdfs`].
    pub bsdfs: Vec<Arc<dyn Bsdf>>,
    by_node: HashMap<Key, usize>,
    /// The default BSDFs once made: of a shape without an emitter, of an emitter.
    default: [Option<usize>; 2],
    /// Every shape: those outside groups and those of the groups.
    pub shapes: Vec<ShapeDesc>,
    /// The shape groups.
    pub groups: Vec<GroupDesc>,
    /// Index in `groups` of each group element built.
    pub groups_by_node: HashMap<Key, usize>,
    /// The instances.
    pub instances: Vec<InstanceDesc>,
    /// Area emitters that shapes carry, nested or by `<ref>`.
    pub area_emitters_used: HashSet<Key>,
}

impl<'c, 'a, 'i> Builder<'c, 'a, 'i> {
    /// An empty scene read from `ctx`.
    pub fn new(ctx: &'c Ctx<'a, 'i>) -> Self {
        Self {
            ctx,
            bsdfs: Vec::new(),
            by_node: HashMap::new(),
            default: [None, None],
            shapes: Vec::new(),
            groups: Vec::new(),
            groups_by_node: HashMap::new(),
            instances: Vec::new(),
            area_emitters_used: HashSet::new(),
        }
    }

    /// Index of the BSDF `obj` in [`SceneDesc::bsdfs`].
    pub fn bsdf_index(&mut self, obj: Obj<'a, 'i>) -> Result<usize> {
        if let Some(&i) = self.by_node.get(&key(obj.node)) {
            return Ok(i);
        }
        let b = build_bsdf(self.ctx, obj)?;
        self.bsdfs.push(b);
        let i = self.bsdfs.len() - 1;
        self.by_node.insert(key(obj.node), i);
        Ok(i)
    }

    /// Mitsuba's BSDF for a shape without one: `diffuse` with reflectance 0.5, or 0 when the shape emits
    /// (Mitsuba 3's `Shape` constructor), so that a light reflects nothing.
    pub fn default_bsdf(&mut self, emitter: bool) -> usize {
        let bsdfs = &mut self.bsdfs;
        *self.default[emitter as usize].get_or_insert_with(|| {
            let reflectance = if emitter { 0.0 } else { 0.5 };
            bsdfs.push(Arc::new(Lambertian::new(Vec3::splat(reflectance))));
            bsdfs.len() - 1
        })
    }
}
