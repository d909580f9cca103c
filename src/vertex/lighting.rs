//! The lighting equation of GL 1.5 section 2.14.1, for one vertex and one face.

use glam::{Vec3, Vec4};

use crate::state::derived::LightSetup;
use crate::state::lighting::Material;

/// The lit color of a vertex at eye position `eye` with (transformed) normal `n`, using
/// material `m`. Returns the primary color plus, when the specular color is separate, the
/// secondary color added (each clamped to [0, 1] first). Alpha is the material's diffuse alpha.
pub fn shade(setup: &LightSetup, m: &Material, eye: Vec4, n: Vec3) -> Vec4 {
    let v = if eye.w != 0.0 {
        eye.truncate() / eye.w
    } else {
        eye.truncate()
    };
    let view_dir = if setup.local_viewer {
        (-v).normalize_or_zero()
    } else {
        Vec3::Z
    };
    let mut color = m.emission.truncate() + m.ambient.truncate() * setup.model_ambient.truncate();
    let mut spec_sum = Vec3::ZERO;
    for l in &setup.lights {
        let (to_light, factor) = if l.positional {
            let p = l.position.truncate() / l.position.w;
            let d = p - v;
            let dist = d.length();
            let unit = if dist > 0.0 { d / dist } else { Vec3::ZERO };
            let k = l.attenuation;
            let denom = k.x + k.y * dist + k.z * dist * dist;
            let mut factor = if denom != 0.0 { 1.0 / denom } else { 0.0 };
            if let Some((dir, cos_cutoff, exponent)) = l.spot {
                let cos_angle = (-unit).dot(dir);
                factor *= if cos_angle >= cos_cutoff {
                    spot_power(cos_angle.max(0.0), exponent)
                } else {
                    0.0
                };
            }
            (unit, factor)
        } else {
            (l.direction, 1.0)
        };
        if factor == 0.0 {
            continue;
        }
        let mut term = m.ambient.truncate() * l.ambient.truncate();
        let n_dot_l = n.dot(to_light);
        if n_dot_l > 0.0 {
            term += n_dot_l * m.diffuse.truncate() * l.diffuse.truncate();
            let h = (to_light + view_dir).normalize_or_zero();
            let n_dot_h = n.dot(h);
            if n_dot_h > 0.0 {
                let s = spot_power(n_dot_h, m.shininess);
                let spec = s * m.specular.truncate() * l.specular.truncate();
                if setup.separate_specular {
                    spec_sum += factor * spec;
                } else {
                    term += spec;
                }
            }
        }
        color += factor * term;
    }
    let mut rgb = color.clamp(Vec3::ZERO, Vec3::ONE);
    if setup.separate_specular {
        rgb += spec_sum.clamp(Vec3::ZERO, Vec3::ONE);
    }
    rgb.extend(m.diffuse.w.clamp(0.0, 1.0))
}

/// `base^exponent` for base in [0, 1], with 0^0 = 1 as C's `pow`.
fn spot_power(base: f32, exponent: f32) -> f32 {
    if exponent == 0.0 {
        1.0
    } else {
        base.powf(exponent)
    }
}
