//! The frame a texture is attached in: a texture written inside an object moves only
//! with the transforms written after it, so attaching one records the inverse of the
//! transforms before it, and moving it into another body re-expresses it there.

use glam::DAffine3;

use crate::scene::graph::{Pigment, Texture, Transform};

/// Where a texture attached now sits relative to the object: the inverse of the
/// transforms so far, so that only later ones move it. A plain colour does not care.
pub(super) fn attachment(world_from_local: DAffine3, texture: &Texture) -> Transform {
    if texture.is_uniform() || world_from_local == DAffine3::IDENTITY {
        Transform::IDENTITY
    } else {
        Transform::new(world_from_local.inverse())
    }
}

/// [`rebase`] for a whole texture: its pigment, normal, pattern and layers.
pub(super) fn rebase_texture(t: &mut Texture, world_from_local: DAffine3, local_from_texture: &Transform) {
    if t.is_uniform() {
        return;
    }
    let world_from_texture = world_from_local * local_from_texture.matrix();
    if world_from_texture != DAffine3::IDENTITY {
        t.move_by(world_from_texture);
    }
}

/// Re-expresses a patterned pigment attached with `local_from_texture` in the frame of
/// the current point of the body (`world_from_local`), ready to be attached again there.
pub(super) fn rebase(p: &mut Pigment, world_from_local: DAffine3, local_from_texture: &Transform) {
    if p.is_uniform() || p.uv_mapped {
        return;
    }
    let world_from_texture = world_from_local * local_from_texture.matrix();
    if world_from_texture != DAffine3::IDENTITY {
        p.transform = p.transform.then(world_from_texture);
    }
}
