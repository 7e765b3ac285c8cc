//! Reading a `<texture>`: the plugin named by its `type`, from `texture::PLUGINS`; each texture element is
//! built once however often it is referenced, and each image file decoded once per `raw` setting.

use crate::plugin::xml::{key, Ctx};
use crate::plugin::Result;
use crate::plugin::{Obj, Props};
use crate::texture::{Texture, PLUGINS};
use std::sync::Arc;

/// Builds the texture `obj` (its nested textures included), as Mitsuba 3 would read it.
pub(crate) fn build_texture<'a, 'i>(ctx: &Ctx<'a, 'i>, obj: Obj<'a, 'i>) -> Result<Arc<dyn Texture>> {
    if let Some(t) = ctx.textures.built.borrow().get(&key(obj.node)) {
        return Ok(t.clone());
    }
    let _guard = ctx.enter(obj.node, obj.at)?;
    let p = Props::new(ctx, obj.node)?;
    let build = p.plugin(PLUGINS, |ty, names| format!("unsupported texture type \"{ty}\"; expected {names}"))?;
    let t = build(&p)?;
    ctx.textures.built.borrow_mut().insert(key(obj.node), t.clone());
    Ok(t)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plugin::xml::Arenas;
    use crate::texture::Textured;
    use glam::{Vec2, Vec3};
    use std::path::Path;

    /// Reads parameter `name` of the first `<bsdf>` of `body` as a float and as a colour, as a BSDF will.
    fn read(body: &str, name: &str) -> (Result<Textured<f32>>, Result<Textured<Vec3>>) {
        let xml = format!("<scene version=\"3.0.0\">{body}</scene>");
        let arenas = Arenas::new();
        let (ctx, root) = crate::loader::read_documents(&arenas, xml, Path::new("probe.xml"), &[]).expect("document");
        let node = ctx.children(root).into_iter().find(|c| c.has_tag_name("bsdf")).expect("a <bsdf>");
        let p = Props::new(&ctx, node).expect("props");
        (
            p.texture_float(name, 0.25, |v| v >= 0.0, "non-negative"),
            p.texture_color(name, Vec3::splat(0.5), |_| true, "any"),
        )
    }

    #[test]
    fn parameters_are_constants_or_textures() {
        let (f, c) = read(r#"<bsdf type="probe"/>"#, "alpha");
        assert_eq!(f.expect("default").constant(), Some(0.25));
        assert_eq!(c.expect("default").constant(), Some(Vec3::splat(0.5)));
        let (f, _) = read(r#"<bsdf type="probe"><float name="alpha" value="0.5"/></bsdf>"#, "alpha");
        assert_eq!(f.expect("float").constant(), Some(0.5));
        let (f, _) = read(r#"<bsdf type="probe"><float name="alpha" value="-1"/></bsdf>"#, "alpha");
        assert!(f.is_err(), "the constant's range is checked");
        let nested = r#"<bsdf type="probe"><texture type="checkerboard" name="alpha"/></bsdf>"#;
        let (f, c) = read(nested, "alpha");
        // eval_1 of the checkerboard: color1 (0.2) where both fractions are below 1/2.
        assert!((f.expect("texture").eval(Vec2::splat(0.25)) - 0.2).abs() < 1e-6);
        assert!((c.expect("texture").eval(Vec2::splat(0.25)) - Vec3::splat(0.4)).abs().max_element() < 1e-6);
        let by_ref = r#"<texture type="rawconstant" id="k"><float name="value" value="0.75"/></texture>
            <bsdf type="probe"><ref id="k" name="alpha"/></bsdf>"#;
        let (f, _) = read(by_ref, "alpha");
        assert_eq!(f.expect("ref").eval(Vec2::ZERO), 0.75);
        let vector = r#"<bsdf type="probe"><texture type="rawconstant" name="alpha"><vector name="value" value="1, 2, 3"/></texture></bsdf>"#;
        let (f, c) = read(vector, "alpha");
        assert!(f.expect_err("a 3-vector has no float value").to_string().contains("3-vector"));
        assert_eq!(c.expect("a colour").eval(Vec2::ZERO), Vec3::new(1.0, 2.0, 3.0));
    }

    #[test]
    fn a_texture_referenced_twice_is_built_once() {
        let xml = r#"<scene version="3.0.0"><texture type="checkerboard" id="t"/>
            <bsdf type="a"><ref id="t" name="x"/></bsdf><bsdf type="b"><ref id="t" name="x"/></bsdf></scene>"#;
        let arenas = Arenas::new();
        let (ctx, root) =
            crate::loader::read_documents(&arenas, xml.to_string(), Path::new("probe.xml"), &[]).expect("document");
        let bsdfs: Vec<_> = ctx.children(root).into_iter().filter(|c| c.has_tag_name("bsdf")).collect();
        let get = |n| match Props::new(&ctx, n).expect("props").texture_color("x", Vec3::ZERO, |_| true, "any") {
            Ok(Textured::Texture(t)) => t,
            other => panic!("{other:?}"),
        };
        assert!(Arc::ptr_eq(&get(bsdfs[0]), &get(bsdfs[1])));
    }
}
