//! glPushAttrib / glPopAttrib through the Rust API: each group puts back what it names
//! (GL 1.5 section 6.1.14 and the attribute column of the state tables), and nothing else.

use super::*;
use crate::gl_enums as gl;

fn ctx() -> Context {
    Context::new(ContextConfig::new(8, 8))
}

fn ints(c: &mut Context, pname: u32) -> Vec<i32> {
    c.get(pname).unwrap().to_ints()
}

fn floats(c: &mut Context, pname: u32) -> Vec<f64> {
    c.get(pname).unwrap().to_doubles()
}

#[test]
fn the_stack_overflows_and_underflows() {
    let mut c = ctx();
    assert_eq!(ints(&mut c, gl::MAX_ATTRIB_STACK_DEPTH), [16]);
    assert_eq!(c.pop_attrib(), Err(GlError::StackUnderflow));
    for k in 0..16 {
        assert_eq!(ints(&mut c, gl::ATTRIB_STACK_DEPTH), [k]);
        c.push_attrib(gl::ALL_ATTRIB_BITS).unwrap();
    }
    assert_eq!(c.push_attrib(gl::CURRENT_BIT), Err(GlError::StackOverflow));
    assert_eq!(ints(&mut c, gl::ATTRIB_STACK_DEPTH), [16]);
    c.begin(gl::POINTS).unwrap();
    assert_eq!(c.pop_attrib(), Err(GlError::InvalidOperation));
    assert_eq!(c.push_attrib(0), Err(GlError::InvalidOperation));
    c.end().unwrap();
    for _ in 0..16 {
        c.pop_attrib().unwrap();
    }
    assert_eq!(c.pop_attrib(), Err(GlError::StackUnderflow));
}

#[test]
fn a_group_restores_its_state_and_nothing_else() {
    let mut c = ctx();
    c.push_attrib(gl::LIGHTING_BIT).unwrap();
    c.enable(gl::LIGHTING).unwrap();
    c.light(gl::LIGHT1, gl::DIFFUSE, &[0.5, 0.25, 0.125, 1.0])
        .unwrap();
    c.shade_model(gl::FLAT).unwrap();
    // Not in the lighting group:
    c.depth_func(gl::GREATER).unwrap();
    c.line_width(3.0).unwrap();
    c.pop_attrib().unwrap();
    assert!(!c.is_enabled(gl::LIGHTING).unwrap());
    assert_eq!(
        c.get_light(gl::LIGHT1, gl::DIFFUSE).unwrap(),
        [0.0, 0.0, 0.0, 1.0]
    );
    assert_eq!(ints(&mut c, gl::SHADE_MODEL), [gl::SMOOTH as i32]);
    assert_eq!(ints(&mut c, gl::DEPTH_FUNC), [gl::GREATER as i32]);
    assert_eq!(floats(&mut c, gl::LINE_WIDTH), [3.0]);
}

#[test]
fn enable_bit_restores_every_flag() {
    let mut c = ctx();
    c.enable(gl::DEPTH_TEST).unwrap();
    c.push_attrib(gl::ENABLE_BIT).unwrap();
    let caps = [
        gl::LIGHTING,
        gl::LIGHT3,
        gl::COLOR_MATERIAL,
        gl::NORMALIZE,
        gl::CLIP_PLANE2,
        gl::SCISSOR_TEST,
        gl::ALPHA_TEST,
        gl::STENCIL_TEST,
        gl::BLEND,
        gl::CULL_FACE,
        gl::POLYGON_OFFSET_FILL,
        gl::LINE_STIPPLE,
        gl::POLYGON_SMOOTH,
        gl::FOG,
        gl::TEXTURE_2D,
        gl::TEXTURE_GEN_S,
        gl::COLOR_SUM,
        gl::MAP2_VERTEX_3,
    ];
    for cap in caps {
        c.enable(cap).unwrap();
    }
    c.disable(gl::DEPTH_TEST).unwrap();
    c.disable(gl::DITHER).unwrap();
    c.pop_attrib().unwrap();
    for cap in caps {
        assert!(!c.is_enabled(cap).unwrap(), "{cap:#x}");
    }
    assert!(c.is_enabled(gl::DEPTH_TEST).unwrap());
    assert!(c.is_enabled(gl::DITHER).unwrap());
}

#[test]
fn current_bit_restores_attributes_and_the_raster_position() {
    let mut c = ctx();
    c.color4f(0.25, 0.5, 0.75, 1.0);
    c.raster_pos(1.0, 2.0, 0.0, 1.0).unwrap();
    let pos = floats(&mut c, gl::CURRENT_RASTER_POSITION);
    c.push_attrib(gl::CURRENT_BIT).unwrap();
    c.color4f(1.0, 0.0, 0.0, 1.0);
    c.normal3f(1.0, 0.0, 0.0);
    c.tex_coord4f(5.0, 6.0, 7.0, 8.0);
    c.raster_pos(3.0, 3.0, 0.0, 1.0).unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(c.current().color, glam::Vec4::new(0.25, 0.5, 0.75, 1.0));
    assert_eq!(c.current().normal, glam::Vec3::Z);
    assert_eq!(c.current().tex[0], glam::Vec4::W);
    assert_eq!(floats(&mut c, gl::CURRENT_RASTER_POSITION), pos);
}

#[test]
fn viewport_and_transform_bits_leave_the_matrices_alone() {
    let mut c = ctx();
    c.push_attrib(gl::VIEWPORT_BIT | gl::TRANSFORM_BIT).unwrap();
    c.viewport(1, 2, 3, 4).unwrap();
    c.depth_range(0.25, 0.5).unwrap();
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.translate(1.0, 0.0, 0.0).unwrap();
    c.clip_plane(gl::CLIP_PLANE0, [1.0, 2.0, 3.0, 4.0]).unwrap();
    c.enable(gl::CLIP_PLANE0).unwrap();
    c.enable(gl::NORMALIZE).unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(ints(&mut c, gl::VIEWPORT), [0, 0, 8, 8]);
    assert_eq!(floats(&mut c, gl::DEPTH_RANGE), [0.0, 1.0]);
    assert_eq!(ints(&mut c, gl::MATRIX_MODE), [gl::MODELVIEW as i32]);
    assert!(!c.is_enabled(gl::CLIP_PLANE0).unwrap());
    assert!(!c.is_enabled(gl::NORMALIZE).unwrap());
    // The projection matrix is no attribute.
    assert_eq!(floats(&mut c, gl::PROJECTION_MATRIX)[12], 1.0);
}

#[test]
fn color_buffer_bit_restores_blending_masks_clear_color_and_draw_buffer() {
    let mut c = Context::new(ContextConfig {
        double_buffered: true,
        ..ContextConfig::new(8, 8)
    });
    c.push_attrib(gl::COLOR_BUFFER_BIT).unwrap();
    c.enable(gl::BLEND).unwrap();
    c.blend_func(gl::SRC_ALPHA, gl::ONE).unwrap();
    c.clear_color(1.0, 0.5, 0.25, 1.0).unwrap();
    c.color_mask(false, true, false, true).unwrap();
    c.draw_buffer(gl::FRONT).unwrap();
    c.enable(gl::ALPHA_TEST).unwrap();
    c.pop_attrib().unwrap();
    assert!(!c.is_enabled(gl::BLEND).unwrap());
    assert!(!c.is_enabled(gl::ALPHA_TEST).unwrap());
    assert_eq!(ints(&mut c, gl::BLEND_SRC), [gl::ONE as i32]);
    assert_eq!(ints(&mut c, gl::BLEND_DST), [gl::ZERO as i32]);
    assert_eq!(floats(&mut c, gl::COLOR_CLEAR_VALUE), [0.0; 4]);
    assert_eq!(c.get(gl::COLOR_WRITEMASK).unwrap().to_bools(), [true; 4]);
    assert_eq!(ints(&mut c, gl::DRAW_BUFFER), [gl::BACK as i32]);
}

#[test]
fn texture_bit_restores_units_bindings_and_object_parameters_not_images() {
    let mut c = ctx();
    let names = c.gen_textures(2).unwrap();
    c.bind_texture(gl::TEXTURE_2D, names[0]).unwrap();
    c.push_attrib(gl::TEXTURE_BIT).unwrap();
    c.tex_parameter(
        gl::TEXTURE_2D,
        gl::TEXTURE_MIN_FILTER,
        &[gl::NEAREST as f32],
    )
    .unwrap();
    c.tex_image(
        2,
        gl::TEXTURE_2D,
        0,
        gl::RGBA as i32,
        [1, 1, 1],
        0,
        gl::RGBA,
        gl::UNSIGNED_BYTE,
        Some(&[1, 2, 3, 4]),
    )
    .unwrap();
    c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[gl::DECAL as f32])
        .unwrap();
    c.active_texture(gl::TEXTURE1).unwrap();
    c.bind_texture(gl::TEXTURE_2D, names[1]).unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(ints(&mut c, gl::ACTIVE_TEXTURE), [gl::TEXTURE0 as i32]);
    assert_eq!(ints(&mut c, gl::TEXTURE_BINDING_2D), [names[0] as i32]);
    assert_eq!(
        c.get_tex_parameter(gl::TEXTURE_2D, gl::TEXTURE_MIN_FILTER)
            .unwrap()
            .to_ints(),
        [gl::NEAREST_MIPMAP_LINEAR as i32]
    );
    assert_eq!(
        c.get_tex_env(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE)
            .unwrap()
            .to_ints(),
        [gl::MODULATE as i32]
    );
    // The image stays.
    assert!(c.is_texture(names[0]).unwrap());
    c.active_texture(gl::TEXTURE1).unwrap();
    assert_eq!(ints(&mut c, gl::TEXTURE_BINDING_2D), [0]);
}

#[test]
fn a_texture_deleted_after_the_push_is_not_bound_again() {
    let mut c = ctx();
    let names = c.gen_textures(1).unwrap();
    c.bind_texture(gl::TEXTURE_2D, names[0]).unwrap();
    c.push_attrib(gl::TEXTURE_BIT).unwrap();
    c.delete_textures(&names).unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(ints(&mut c, gl::TEXTURE_BINDING_2D), [0]);
    assert!(!c.is_texture(names[0]).unwrap());
}

#[test]
fn pixel_mode_bit_keeps_the_pixel_maps() {
    let mut c = ctx();
    c.push_attrib(gl::PIXEL_MODE_BIT).unwrap();
    c.pixel_zoom(2.0, 3.0).unwrap();
    c.pixel_transfer(gl::RED_SCALE, 0.5).unwrap();
    c.pixel_map(gl::PIXEL_MAP_R_TO_R, MapType::Float, &[0.0, 0.5])
        .unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(floats(&mut c, gl::ZOOM_X), [1.0]);
    assert_eq!(floats(&mut c, gl::RED_SCALE), [1.0]);
    assert_eq!(ints(&mut c, gl::PIXEL_MAP_R_TO_R_SIZE), [2]);
}

#[test]
fn other_groups() {
    let mut c = Context::new(ContextConfig {
        stencil: true,
        ..ContextConfig::new(8, 8)
    });
    c.push_attrib(
        gl::POINT_BIT
            | gl::LINE_BIT
            | gl::POLYGON_BIT
            | gl::POLYGON_STIPPLE_BIT
            | gl::FOG_BIT
            | gl::DEPTH_BUFFER_BIT
            | gl::STENCIL_BUFFER_BIT
            | gl::SCISSOR_BIT
            | gl::HINT_BIT
            | gl::LIST_BIT
            | gl::ACCUM_BUFFER_BIT,
    )
    .unwrap();
    c.point_size(4.0).unwrap();
    c.line_width(2.0).unwrap();
    c.line_stipple(3, 0xf0f0).unwrap();
    c.cull_face(gl::FRONT).unwrap();
    c.polygon_mode(gl::FRONT_AND_BACK, gl::LINE).unwrap();
    c.polygon_offset(1.0, 2.0).unwrap();
    c.polygon_stipple(&[0x55; 128]).unwrap();
    c.fog(gl::FOG_DENSITY, &[0.5]).unwrap();
    c.depth_mask(false).unwrap();
    c.clear_depth(0.5).unwrap();
    c.stencil_func(gl::EQUAL, 3, 0x0f).unwrap();
    c.scissor(1, 1, 2, 2).unwrap();
    c.hint(gl::FOG_HINT, gl::NICEST).unwrap();
    c.list_base(7).unwrap();
    c.clear_accum(0.5, 0.5, 0.5, 0.5).unwrap();
    c.pop_attrib().unwrap();
    assert_eq!(floats(&mut c, gl::POINT_SIZE), [1.0]);
    assert_eq!(floats(&mut c, gl::LINE_WIDTH), [1.0]);
    assert_eq!(ints(&mut c, gl::LINE_STIPPLE_PATTERN), [0xffff]);
    assert_eq!(ints(&mut c, gl::LINE_STIPPLE_REPEAT), [1]);
    assert_eq!(ints(&mut c, gl::CULL_FACE_MODE), [gl::BACK as i32]);
    assert_eq!(ints(&mut c, gl::POLYGON_MODE), [gl::FILL as i32; 2]);
    assert_eq!(floats(&mut c, gl::POLYGON_OFFSET_FACTOR), [0.0]);
    let mut stipple = vec![0u8; c.get_polygon_stipple_size()];
    c.get_polygon_stipple(&mut stipple).unwrap();
    assert!(stipple.iter().all(|&b| b == 0xff));
    assert_eq!(floats(&mut c, gl::FOG_DENSITY), [1.0]);
    assert_eq!(c.get(gl::DEPTH_WRITEMASK).unwrap().to_bools(), [true]);
    assert_eq!(floats(&mut c, gl::DEPTH_CLEAR_VALUE), [1.0]);
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::ALWAYS as i32]);
    assert_eq!(ints(&mut c, gl::SCISSOR_BOX), [0, 0, 8, 8]);
    assert_eq!(ints(&mut c, gl::FOG_HINT), [gl::DONT_CARE as i32]);
    assert_eq!(ints(&mut c, gl::LIST_BASE), [0]);
    assert_eq!(floats(&mut c, gl::ACCUM_CLEAR_VALUE), [0.0; 4]);
}
