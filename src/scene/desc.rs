//! The plain scene description a loader produces and no backend owns.
//!
//! Everything is already in world space (a group's shapes in the group's space) and validated: the render-ready scene is built from it without
//! further checks on user input. Each node keeps the place in the scene file it came from.

use crate::geometry::{Instance, Shape};

use crate::camera::CameraDesc;
use crate::light::AreaEmitterDesc;
use crate::plugin::SourceLoc;
use std::any::Any;
use std::fmt::Debug;

/// One shape with its material.
#[derive(Clone, Debug)]
pub struct ShapeDesc {
    /// Geometry, in world space (in its group's space for a shape of a group).
    pub shape: Shape,
    /// Index into [`SceneDesc::bsdfs`].
    pub bsdf: usize,
    /// Area emitter attached to this shape.
    pub emitter: Option<AreaEmitterDesc>,
    /// For a sphere: normals point inwards (Mitsuba's `flip_normals`, or a mirroring `to_world`).
    /// Always false for meshes and quads, whose orientation is in their winding.
    pub flip_normals: bool,
    /// How its texture coordinates are found (Mitsuba's parameterisation of the shape it stands for).
    pub uv: crate::geometry::UvMap,
    /// Where it was declared.
    pub loc: SourceLoc,
}

/// A shape group (Mitsuba's `shapegroup`): shapes seen only through the instances of the group.
#[derive(Clone, Debug)]
pub struct GroupDesc {
    /// Indices into [`SceneDesc::shapes`] of its shapes, which are in the group's space.
    pub shapes: Vec<usize>,
    /// Where it was declared.
    pub loc: SourceLoc,
}

/// A placement of a shape group (Mitsuba's `instance`).
#[derive(Clone, Debug)]
pub struct InstanceDesc {
    /// The group (an index into [`SceneDesc::groups`]) and its placement.
    pub instance: Instance,
    /// Where it was declared.
    pub loc: SourceLoc,
}

/// A light that is not on a shape (`point`, `spot`, `directional`, `constant`, `envmap`), not yet placed
/// in its scene.
#[derive(Clone, Debug)]
pub struct EmitterDesc {
    /// The light.
    pub light: std::sync::Arc<dyn crate::light::Light>,
    /// Where it was declared.
    pub loc: SourceLoc,
}

impl EmitterDesc {
    /// A light declared nowhere (scenes built in code).
    pub fn new(light: impl crate::light::Light + 'static) -> Self {
        Self { light: std::sync::Arc::new(light), loc: SourceLoc::default() }
    }
}

/// The parameters of one integrator plugin, which its file in [`crate::integrator`] reads, checks and
/// renders with. [`IntegratorDesc`] holds them without knowing the plugin.
pub trait IntegratorParams: Any + Clone + Debug + PartialEq + Send + Sync {
    /// The plugin's name in `crate::integrator::PLUGINS` (the `type` Mitsuba writes, e.g. `path`).
    const PLUGIN: &'static str;
}

/// [`IntegratorParams`] as an object.
trait DynParams: Any + Debug + Send + Sync {
    fn plugin(&self) -> &'static str;
    fn as_any(&self) -> &dyn Any;
    fn as_any_mut(&mut self) -> &mut dyn Any;
    fn clone_box(&self) -> Box<dyn DynParams>;
    fn eq_dyn(&self, other: &dyn DynParams) -> bool;
}

impl<T: IntegratorParams> DynParams for T {
    fn plugin(&self) -> &'static str {
        T::PLUGIN
    }
    fn as_any(&self) -> &dyn Any {
        self
    }
    fn as_any_mut(&mut self) -> &mut dyn Any {
        self
    }
    fn clone_box(&self) -> Box<dyn DynParams> {
        Box::new(self.clone())
    }
    fn eq_dyn(&self, other: &dyn DynParams) -> bool {
        other.as_any().downcast_ref::<T>() == Some(self)
    }
}

/// The integrator the scene asks for: a plugin's parameters (Mitsuba 3's default, `path`, unless the
/// scene names another).
pub struct IntegratorDesc(Box<dyn DynParams>);

impl IntegratorDesc {
    /// The integrator with parameters `params`.
    pub fn new<T: IntegratorParams>(params: T) -> Self {
        Self(Box::new(params))
    }

    /// The plugin's name.
    pub fn plugin(&self) -> &'static str {
        self.0.plugin()
    }

    /// The parameters, if they are a `T`'s.
    pub fn get<T: IntegratorParams>(&self) -> Option<&T> {
        self.0.as_any().downcast_ref()
    }

    /// The parameters to change, if they are a `T`'s.
    pub fn get_mut<T: IntegratorParams>(&mut self) -> Option<&mut T> {
        self.0.as_any_mut().downcast_mut()
    }
}

impl<T: IntegratorParams> From<T> for IntegratorDesc {
    fn from(params: T) -> Self {
        Self::new(params)
    }
}

impl Clone for IntegratorDesc {
    fn clone(&self) -> Self {
        Self(self.0.clone_box())
    }
}

impl PartialEq for IntegratorDesc {
    fn eq(&self, other: &Self) -> bool {
        self.0.eq_dyn(&*other.0)
    }
}

impl Debug for IntegratorDesc {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

/// A whole scene as loaded.
#[derive(Clone, Debug)]
pub struct SceneDesc {
    /// Shapes with their materials: those outside groups, and those of the groups.
    pub shapes: Vec<ShapeDesc>,
    /// Shape groups.
    pub groups: Vec<GroupDesc>,
    /// Instances of the groups.
    pub instances: Vec<InstanceDesc>,
    /// BSDFs referenced by the shapes.
    pub bsdfs: Vec<std::sync::Arc<dyn crate::bsdf::Bsdf>>,
    /// The lights that are not on shapes.
    pub emitters: Vec<EmitterDesc>,
    /// The sensor.
    pub camera: CameraDesc,
    /// The integrator.
    pub integrator: IntegratorDesc,
    /// Some plugin reads texture coordinates or the tangent `dp_du` (a texture, an anisotropic roughness):
    /// surface points then carry both (see [`crate::geometry::Geometry::with_uv`]).
    pub with_uv: bool,
}
