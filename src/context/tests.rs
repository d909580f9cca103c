//! Error codes and state rules of the GL 1.5 spec (section 2.5 and the per-call errors),
//! through the Rust API, the way the C layer records them.

use super::*;
use crate::gl_enums as gl;

fn ctx() -> Context {
    Context::new(ContextConfig::new(16, 8))
}

/// Runs a call the way the C boundary does: its error goes into the sticky flag.
fn rec(c: &mut Context, f: impl FnOnce(&mut Context) -> GlResult) {
    let r = f(c);
    c.record(r);
}

#[test]
fn first_error_sticks_until_read() {
    let mut c = ctx();
    rec(&mut c, |c| c.begin(0xFFFF));
    rec(&mut c, |c| c.viewport(0, 0, -1, 1));
    assert_eq!(c.get_error(), gl::INVALID_ENUM);
    assert_eq!(c.get_error(), gl::NO_ERROR);
}

#[test]
fn begin_end_rules() {
    let mut c = ctx();
    assert_eq!(c.begin(0x7777), Err(GlError::InvalidEnum));
    assert!(!c.in_begin_end());
    assert_eq!(c.end(), Err(GlError::InvalidOperation));
    c.begin(gl::TRIANGLES).unwrap();
    assert_eq!(c.begin(gl::POINTS), Err(GlError::InvalidOperation));
    // Calls not allowed between glBegin and glEnd fail and change nothing.
    assert_eq!(
        c.matrix_mode(gl::PROJECTION),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.translate(1.0, 0.0, 0.0), Err(GlError::InvalidOperation));
    assert_eq!(c.enable(gl::LIGHTING), Err(GlError::InvalidOperation));
    assert_eq!(
        c.clear(gl::COLOR_BUFFER_BIT),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.get(gl::VIEWPORT), Err(GlError::InvalidOperation));
    assert_eq!(
        c.light(gl::LIGHT0, gl::DIFFUSE, &[1.0; 4]),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.push_matrix(), Err(GlError::InvalidOperation));
    assert_eq!(
        c.get_error(),
        0,
        "glGetError inside glBegin/glEnd returns 0"
    );
    // ...and records GL_INVALID_OPERATION, seen after glEnd.
    // Allowed: vertices, current attributes, materials.
    c.color3f(1.0, 0.0, 0.0);
    c.normal3f(0.0, 0.0, 1.0);
    assert_eq!(
        c.material(gl::FRONT, gl::DIFFUSE, &[1.0, 0.0, 0.0, 1.0]),
        Ok(())
    );
    c.vertex2f(0.0, 0.0);
    c.end().unwrap();
    assert_eq!(c.get_error(), gl::INVALID_OPERATION);
    assert_eq!(
        c.get(gl::MATRIX_MODE).unwrap().to_ints(),
        vec![gl::MODELVIEW as i32]
    );
    assert!(!c.is_enabled(gl::LIGHTING).unwrap());
    assert_eq!(c.get(gl::MODELVIEW_STACK_DEPTH).unwrap().to_ints(), vec![1]);
}

#[test]
fn matrix_stacks_overflow_and_underflow() {
    let mut c = ctx();
    assert_eq!(c.pop_matrix(), Err(GlError::StackUnderflow));
    for _ in 1..32 {
        c.push_matrix().unwrap();
    }
    c.translate(1.0, 2.0, 3.0).unwrap();
    let before = c.get(gl::MODELVIEW_MATRIX).unwrap();
    assert_eq!(c.push_matrix(), Err(GlError::StackOverflow));
    assert_eq!(c.get(gl::MODELVIEW_MATRIX).unwrap(), before);
    assert_eq!(
        c.get(gl::MODELVIEW_STACK_DEPTH).unwrap().to_ints(),
        vec![32]
    );
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.push_matrix().unwrap();
    assert_eq!(
        c.get(gl::PROJECTION_STACK_DEPTH).unwrap().to_ints(),
        vec![2]
    );
    c.pop_matrix().unwrap();
    assert_eq!(c.pop_matrix(), Err(GlError::StackUnderflow));
    assert_eq!(c.matrix_mode(gl::COLOR), Err(GlError::InvalidEnum));
}

#[test]
fn invalid_values_change_nothing() {
    let mut c = ctx();
    assert_eq!(c.viewport(0, 0, -1, 5), Err(GlError::InvalidValue));
    assert_eq!(c.get(gl::VIEWPORT).unwrap().to_ints(), vec![0, 0, 16, 8]);
    assert_eq!(
        c.frustum(-1.0, 1.0, -1.0, 1.0, 0.0, 10.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.frustum(-1.0, -1.0, -1.0, 1.0, 1.0, 10.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.ortho(0.0, 1.0, 0.0, 1.0, 2.0, 2.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(c.get(gl::MODELVIEW_MATRIX).unwrap().to_doubles()[0], 1.0);
    assert_eq!(
        c.light(gl::LIGHT0 + 8, gl::DIFFUSE, &[1.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.light(gl::LIGHT0, gl::SHININESS, &[1.0]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.light_f(gl::LIGHT1, gl::SPOT_CUTOFF, 100.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.light_f(gl::LIGHT1, gl::SPOT_EXPONENT, 129.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.light_f(gl::LIGHT1, gl::LINEAR_ATTENUATION, -1.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.light_f(gl::LIGHT1, gl::POSITION, 1.0),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.get_light(gl::LIGHT1, gl::SPOT_CUTOFF).unwrap(),
        vec![180.0]
    );
    assert_eq!(
        c.material_f(gl::FRONT, gl::SHININESS, 200.0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.material(gl::LEFT, gl::DIFFUSE, &[1.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.get_material(gl::FRONT, gl::SHININESS).unwrap(), vec![0.0]);
    assert_eq!(
        c.get_material(gl::FRONT_AND_BACK, gl::SHININESS),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.light_model(gl::LIGHT_MODEL_COLOR_CONTROL, &[gl::FLAT as f32]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.clear(0x8000_0000), Err(GlError::InvalidValue));
    assert_eq!(c.enable(gl::TRIANGLES), Err(GlError::InvalidEnum));
    assert_eq!(c.depth_func(gl::ONE), Err(GlError::InvalidEnum));
    assert_eq!(c.shade_model(gl::LINE), Err(GlError::InvalidEnum));
    assert_eq!(c.cull_face(gl::LEFT), Err(GlError::InvalidEnum));
    assert_eq!(c.front_face(gl::FRONT), Err(GlError::InvalidEnum));
    assert_eq!(c.point_size(0.0), Err(GlError::InvalidValue));
    assert_eq!(c.line_width(-1.0), Err(GlError::InvalidValue));
    assert_eq!(c.scissor(0, 0, -2, 1), Err(GlError::InvalidValue));
    assert_eq!(
        c.pixel_store(gl::PACK_ALIGNMENT, 3),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.pixel_store(gl::PACK_ROW_LENGTH, -1),
        Err(GlError::InvalidValue)
    );
    assert_eq!(c.pixel_store(gl::TEXTURE_2D, 1), Err(GlError::InvalidEnum));
    assert_eq!(c.get(gl::PACK_ALIGNMENT).unwrap().to_ints(), vec![4]);
    assert_eq!(c.get(0x1234), Err(GlError::InvalidEnum));
    assert_eq!(c.get_string(gl::LIGHTING), Err(GlError::InvalidEnum));
    assert_eq!(c.hint(gl::LIGHTING, gl::NICEST), Err(GlError::InvalidEnum));
    assert_eq!(
        c.polygon_mode(gl::FRONT, gl::FLAT),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.color_material(gl::FRONT, gl::SHININESS),
        Err(GlError::InvalidEnum)
    );
}

#[test]
fn read_pixels_errors_and_layout() {
    let mut c = ctx();
    c.clear_color(1.0, 0.5, 0.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    let mut buf = vec![0u8; 1024];
    assert_eq!(
        c.read_pixels(0, 0, 2, 2, gl::TEXTURE_2D, gl::UNSIGNED_BYTE, &mut buf),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.read_pixels(0, 0, 2, 2, gl::RGB, gl::TEXTURE_2D, &mut buf),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.read_pixels(0, 0, -2, 2, gl::RGB, gl::UNSIGNED_BYTE, &mut buf),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.read_pixels(0, 0, 16, 8, gl::RGBA, gl::FLOAT, &mut buf[..10]),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut buf),
        Err(GlError::InvalidOperation)
    );
    // RGB with the default alignment of 4: a 3-pixel row takes 9 bytes, padded to 12.
    assert_eq!(
        c.read_pixels_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE),
        Ok(12 + 9)
    );
    c.read_pixels(0, 0, 3, 2, gl::RGB, gl::UNSIGNED_BYTE, &mut buf)
        .unwrap();
    assert_eq!(&buf[..3], &[255, 128, 0]);
    assert_eq!(&buf[12..15], &[255, 128, 0]);
    assert_eq!(&buf[9..12], &[0, 0, 0], "padding untouched");
    c.pixel_store(gl::PACK_ALIGNMENT, 1).unwrap();
    assert_eq!(c.read_pixels_size(3, 2, gl::RGB, gl::UNSIGNED_BYTE), Ok(18));
    let mut f = vec![0u8; 4 * 4];
    c.read_pixels(5, 5, 1, 1, gl::RGBA, gl::FLOAT, &mut f)
        .unwrap();
    let g = f32::from_ne_bytes([f[4], f[5], f[6], f[7]]);
    assert!((g - 128.0 / 255.0).abs() < 1e-6);
    let mut l = [0u8; 1];
    c.read_pixels(0, 0, 1, 1, gl::LUMINANCE, gl::UNSIGNED_BYTE, &mut l)
        .unwrap();
    assert_eq!(l[0], 255, "luminance is r + g + b, clamped");
    let mut d = [0u8; 4];
    c.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut d)
        .unwrap();
    assert_eq!(f32::from_ne_bytes(d), 1.0);
    let mut nodepth = Context::new(ContextConfig {
        depth: false,
        ..ContextConfig::new(4, 4)
    });
    assert_eq!(
        nodepth.read_pixels(0, 0, 1, 1, gl::DEPTH_COMPONENT, gl::FLOAT, &mut d),
        Err(GlError::InvalidOperation)
    );
}

#[test]
fn get_conversions_follow_the_spec() {
    let mut c = ctx();
    c.color4f(1.0, 0.0, -1.0, 0.5);
    let ints = c.get(gl::CURRENT_COLOR).unwrap().to_ints();
    assert_eq!(ints[0], i32::MAX);
    assert_eq!(ints[1], 0);
    assert_eq!(ints[2], -i32::MAX);
    assert_eq!(
        c.get(gl::CURRENT_COLOR).unwrap().to_bools(),
        vec![true, false, true, true]
    );
    c.line_width(2.6).unwrap();
    assert_eq!(c.get(gl::LINE_WIDTH).unwrap().to_ints(), vec![3]);
    assert_eq!(c.get(gl::DEPTH_TEST).unwrap().to_doubles(), vec![0.0]);
    assert_eq!(
        c.get(gl::DEPTH_FUNC).unwrap().to_ints(),
        vec![gl::LESS as i32]
    );
    assert_eq!(
        c.get(gl::LIGHT_MODEL_AMBIENT).unwrap().to_doubles()[0] as f32,
        0.2
    );
}

#[test]
fn light_position_uses_the_modelview_at_set_time() {
    let mut c = ctx();
    c.translate(1.0, 2.0, 3.0).unwrap();
    c.light(gl::LIGHT0, gl::POSITION, &[0.0, 0.0, 0.0, 1.0])
        .unwrap();
    c.light(gl::LIGHT0, gl::SPOT_DIRECTION, &[0.0, 0.0, -1.0])
        .unwrap();
    c.load_identity().unwrap();
    assert_eq!(
        c.get_light(gl::LIGHT0, gl::POSITION).unwrap(),
        vec![1.0, 2.0, 3.0, 1.0]
    );
    assert_eq!(
        c.get_light(gl::LIGHT0, gl::SPOT_DIRECTION).unwrap(),
        vec![0.0, 0.0, -1.0],
        "directions ignore translation"
    );
}

#[test]
fn color_material_tracks_the_current_color() {
    let mut c = ctx();
    c.color_material(gl::FRONT, gl::DIFFUSE).unwrap();
    c.enable(gl::COLOR_MATERIAL).unwrap();
    c.color3f(0.25, 0.5, 0.75);
    assert_eq!(
        c.get_material(gl::FRONT, gl::DIFFUSE).unwrap(),
        vec![0.25, 0.5, 0.75, 1.0]
    );
    assert_eq!(
        c.get_material(gl::BACK, gl::DIFFUSE).unwrap(),
        vec![0.8, 0.8, 0.8, 1.0]
    );
    c.disable(gl::COLOR_MATERIAL).unwrap();
    c.color3f(1.0, 1.0, 1.0);
    assert_eq!(
        c.get_material(gl::FRONT, gl::DIFFUSE).unwrap(),
        vec![0.25, 0.5, 0.75, 1.0]
    );
}

#[test]
fn unimplemented_capabilities_are_recorded_not_rejected() {
    let mut c = ctx();
    c.enable(gl::STENCIL_TEST).unwrap();
    assert!(c.is_enabled(gl::STENCIL_TEST).unwrap());
    c.disable(gl::STENCIL_TEST).unwrap();
    assert!(!c.is_enabled(gl::STENCIL_TEST).unwrap());
}

#[test]
fn scissor_limits_clear_but_viewport_does_not() {
    let mut c = ctx();
    c.viewport(0, 0, 4, 4).unwrap();
    c.clear_color(1.0, 1.0, 1.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    assert_eq!(c.framebuffer().pixel(15, 7), [255; 4]);
    c.clear_color(0.0, 0.0, 0.0, 0.0).unwrap();
    c.scissor(2, 2, 3, 3).unwrap();
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    assert_eq!(c.framebuffer().pixel(3, 3), [0; 4]);
    assert_eq!(c.framebuffer().pixel(1, 1), [255; 4]);
    assert_eq!(c.framebuffer().pixel(5, 5), [255; 4]);
}

#[test]
fn depth_test_and_mask() {
    let mut c = ctx();
    c.enable(gl::DEPTH_TEST).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)
        .unwrap();
    let quad = |c: &mut Context, z: f32, r: f32| {
        c.color3f(r, 1.0 - r, 0.0);
        c.begin(gl::QUADS).unwrap();
        c.vertex3f(-1.0, -1.0, z);
        c.vertex3f(1.0, -1.0, z);
        c.vertex3f(1.0, 1.0, z);
        c.vertex3f(-1.0, 1.0, z);
        c.end().unwrap();
    };
    quad(&mut c, 0.0, 1.0);
    quad(&mut c, 0.5, 0.0); // farther: fails GL_LESS
    assert_eq!(c.framebuffer().pixel(3, 3), [255, 0, 0, 255]);
    c.depth_func(gl::GREATER).unwrap();
    c.depth_mask(false).unwrap();
    quad(&mut c, 0.5, 0.0); // passes, depth not written
    assert_eq!(c.framebuffer().pixel(3, 3), [0, 255, 0, 255]);
    assert!((c.framebuffer().depth_at(3, 3).unwrap() - 0.5).abs() < 1e-6);
}

#[test]
fn polygon_offset_state_queries_and_errors() {
    let mut c = ctx();
    assert_eq!(
        c.get(gl::POLYGON_OFFSET_FACTOR).unwrap(),
        GetValue::Float(vec![0.0])
    );
    assert_eq!(
        c.get(gl::POLYGON_OFFSET_UNITS).unwrap(),
        GetValue::Float(vec![0.0])
    );
    c.polygon_offset(1.5, -2.0).unwrap();
    assert_eq!(
        c.get(gl::POLYGON_OFFSET_FACTOR).unwrap(),
        GetValue::Float(vec![1.5])
    );
    assert_eq!(
        c.get(gl::POLYGON_OFFSET_UNITS).unwrap(),
        GetValue::Float(vec![-2.0])
    );
    for cap in [
        gl::POLYGON_OFFSET_POINT,
        gl::POLYGON_OFFSET_LINE,
        gl::POLYGON_OFFSET_FILL,
    ] {
        assert_eq!(c.is_enabled(cap), Ok(false));
        c.enable(cap).unwrap();
        assert_eq!(c.is_enabled(cap), Ok(true));
        assert_eq!(c.get(cap).unwrap(), GetValue::Bool(vec![true]));
    }
    c.disable(gl::POLYGON_OFFSET_LINE).unwrap();
    assert_eq!(c.is_enabled(gl::POLYGON_OFFSET_LINE), Ok(false));
    assert_eq!(c.is_enabled(gl::POLYGON_OFFSET_FILL), Ok(true));
    c.begin(gl::TRIANGLES).unwrap();
    assert_eq!(c.polygon_offset(3.0, 3.0), Err(GlError::InvalidOperation));
    c.end().unwrap();
    assert_eq!(
        c.get(gl::POLYGON_OFFSET_FACTOR).unwrap(),
        GetValue::Float(vec![1.5])
    );
}

/// A filled triangle with a depth slope of 1/64 per pixel and its offset copy: with
/// glPolygonOffset(1, 0) the copy's depths are larger by exactly the slope, so with
/// GL_LESS it fails everywhere; with (-1, 0) it passes everywhere; units move by whole
/// depth units.
#[test]
fn polygon_offset_moves_fill_depth_by_slope_and_units() {
    let run = |factor: f32, units: f32| -> Vec<u32> {
        let mut c = Context::new(ContextConfig {
            width: 64,
            height: 4,
            depth: true,
            double_buffered: false,
            alpha: false,
            ..ContextConfig::new(64, 4)
        });
        c.ortho(0.0, 64.0, 0.0, 4.0, 0.0, -1.0).unwrap(); // window z = eye z
        c.enable(gl::DEPTH_TEST).unwrap();
        c.clear(gl::DEPTH_BUFFER_BIT).unwrap();
        let quad = |c: &mut Context| {
            c.begin(gl::QUADS).unwrap();
            c.vertex3f(0.0, 0.0, 0.0);
            c.vertex3f(64.0, 0.0, 1.0);
            c.vertex3f(64.0, 4.0, 1.0);
            c.vertex3f(0.0, 4.0, 0.0);
            c.end().unwrap();
        };
        quad(&mut c);
        c.enable(gl::POLYGON_OFFSET_FILL).unwrap();
        c.polygon_offset(factor, units).unwrap();
        c.depth_func(gl::ALWAYS).unwrap();
        quad(&mut c);
        c.finish().unwrap();
        c.framebuffer().depth_row(1).to_vec()
    };
    let plain = run(0.0, 0.0);
    let slope = run(1.0, 0.0);
    let units = run(0.0, 8.0);
    // One pixel's worth of slope: 1/64 of the depth range (262143.98 units).
    for x in 4..60 {
        let d = slope[x] as f64 - plain[x] as f64;
        assert!(
            (d - 16_777_215.0 / 64.0).abs() <= 2.0,
            "x {x}: {d} plain {} slope {} units {}",
            plain[x],
            slope[x],
            units[x]
        );
        assert_eq!(units[x] as i64 - plain[x] as i64, 8, "x {x}");
    }
}

#[test]
fn clip_planes_are_stored_in_eye_coordinates_with_their_enables() {
    let mut c = ctx();
    assert_eq!(c.get(gl::MAX_CLIP_PLANES).unwrap().to_ints(), vec![6]);
    assert_eq!(c.get_clip_plane(gl::CLIP_PLANE3), Ok([0.0; 4]));
    // Under a translation by (0, 0, -8), the plane z >= 0 (0, 0, 1, 0) in object
    // coordinates is z_eye + 8 >= 0: (0, 0, 1, 8) = p M^-1.
    c.translate(0.0, 0.0, -8.0).unwrap();
    c.clip_plane(gl::CLIP_PLANE0, [0.0, 0.0, 1.0, 0.0]).unwrap();
    assert_eq!(c.get_clip_plane(gl::CLIP_PLANE0), Ok([0.0, 0.0, 1.0, 8.0]));
    // A rotation by 90 degrees about z turns x >= 0 into y_eye >= 0.
    c.load_identity().unwrap();
    c.rotate(90.0, 0.0, 0.0, 1.0).unwrap();
    c.clip_plane(gl::CLIP_PLANE5, [1.0, 0.0, 0.0, 0.0]).unwrap();
    let p = c.get_clip_plane(gl::CLIP_PLANE5).unwrap();
    assert!(
        p[0].abs() < 1e-6 && (p[1] - 1.0).abs() < 1e-6 && p[2] == 0.0,
        "{p:?}"
    );
    assert_eq!(
        c.clip_plane(gl::CLIP_PLANE0 + 6, [1.0; 4]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.get_clip_plane(gl::LIGHT0), Err(GlError::InvalidEnum));
    assert_eq!(c.is_enabled(gl::CLIP_PLANE2), Ok(false));
    c.enable(gl::CLIP_PLANE2).unwrap();
    assert_eq!(c.is_enabled(gl::CLIP_PLANE2), Ok(true));
    assert_eq!(c.get(gl::CLIP_PLANE2).unwrap(), GetValue::Bool(vec![true]));
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.clip_plane(gl::CLIP_PLANE0, [0.0; 4]),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    assert_eq!(c.get_clip_plane(gl::CLIP_PLANE0), Ok([0.0, 0.0, 1.0, 8.0]));
}

#[test]
fn blend_alpha_and_logic_op_state_queries_and_errors() {
    let mut c = ctx();
    let ints = |c: &mut Context, p: u32| c.get(p).unwrap().to_ints();
    assert_eq!(ints(&mut c, gl::BLEND_SRC), vec![gl::ONE as i32]);
    assert_eq!(ints(&mut c, gl::BLEND_DST), vec![gl::ZERO as i32]);
    assert_eq!(ints(&mut c, gl::BLEND_EQUATION), vec![gl::FUNC_ADD as i32]);
    assert_eq!(ints(&mut c, gl::ALPHA_TEST_FUNC), vec![gl::ALWAYS as i32]);
    assert_eq!(ints(&mut c, gl::LOGIC_OP_MODE), vec![gl::COPY as i32]);
    c.blend_func_separate(gl::SRC_ALPHA, gl::ONE_MINUS_SRC_ALPHA, gl::ONE, gl::ZERO)
        .unwrap();
    assert_eq!(ints(&mut c, gl::BLEND_SRC_RGB), vec![gl::SRC_ALPHA as i32]);
    assert_eq!(
        ints(&mut c, gl::BLEND_DST_RGB),
        vec![gl::ONE_MINUS_SRC_ALPHA as i32]
    );
    assert_eq!(ints(&mut c, gl::BLEND_SRC_ALPHA), vec![gl::ONE as i32]);
    assert_eq!(ints(&mut c, gl::BLEND_DST_ALPHA), vec![gl::ZERO as i32]);
    // GL_SRC_ALPHA_SATURATE is a source factor only; a bad call changes nothing.
    assert_eq!(
        c.blend_func(gl::ONE, gl::SRC_ALPHA_SATURATE),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.blend_func(0x1234, gl::ONE), Err(GlError::InvalidEnum));
    assert_eq!(ints(&mut c, gl::BLEND_SRC_RGB), vec![gl::SRC_ALPHA as i32]);
    c.blend_func(gl::SRC_ALPHA_SATURATE, gl::ONE).unwrap();
    assert_eq!(c.blend_equation(gl::LOGIC_OP), Err(GlError::InvalidEnum));
    c.blend_equation(gl::MAX).unwrap();
    assert_eq!(ints(&mut c, gl::BLEND_EQUATION), vec![gl::MAX as i32]);
    c.blend_color(2.0, -1.0, 0.5, 0.25).unwrap();
    assert_eq!(
        c.get(gl::BLEND_COLOR).unwrap(),
        GetValue::Normalized(vec![1.0, 0.0, 0.5, 0.25])
    );
    assert_eq!(c.alpha_func(0x7777, 0.5), Err(GlError::InvalidEnum));
    c.alpha_func(gl::GEQUAL, 3.0).unwrap();
    assert_eq!(
        c.get(gl::ALPHA_TEST_REF).unwrap(),
        GetValue::Normalized(vec![1.0])
    );
    assert_eq!(c.logic_op(gl::SET + 1), Err(GlError::InvalidEnum));
    assert_eq!(c.logic_op(gl::CLEAR - 1), Err(GlError::InvalidEnum));
    c.logic_op(gl::XOR).unwrap();
    assert_eq!(ints(&mut c, gl::LOGIC_OP_MODE), vec![gl::XOR as i32]);
    for cap in [gl::BLEND, gl::ALPHA_TEST, gl::COLOR_LOGIC_OP] {
        assert_eq!(c.is_enabled(cap), Ok(false));
        c.enable(cap).unwrap();
        assert_eq!(c.is_enabled(cap), Ok(true));
    }
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.blend_func(gl::ONE, gl::ONE),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.alpha_func(gl::LESS, 0.0), Err(GlError::InvalidOperation));
    c.end().unwrap();
}

/// The alpha test runs before the depth test: a fragment it discards writes no depth.
#[test]
fn fragments_failing_the_alpha_test_write_no_depth() {
    let mut c = Context::new(ContextConfig {
        width: 8,
        height: 8,
        depth: true,
        double_buffered: false,
        alpha: false,
        ..ContextConfig::new(8, 8)
    });
    c.ortho(0.0, 8.0, 0.0, 8.0, -1.0, 1.0).unwrap();
    c.enable(gl::DEPTH_TEST).unwrap();
    c.enable(gl::ALPHA_TEST).unwrap();
    c.alpha_func(gl::GREATER, 0.5).unwrap();
    c.clear(gl::DEPTH_BUFFER_BIT | gl::COLOR_BUFFER_BIT)
        .unwrap();
    // Left half alpha 0.25 (discarded), right half 0.75 (kept), at depth 0.5.
    for (x0, a) in [(0.0, 0.25), (4.0, 0.75)] {
        c.color4f(1.0, 1.0, 1.0, a);
        c.rect(x0, 0.0, x0 + 4.0, 8.0).unwrap();
    }
    c.finish().unwrap();
    let fb = c.framebuffer();
    for x in 0..8u32 {
        let kept = x >= 4;
        assert_eq!(fb.pixel(x, 3)[0] == 255, kept, "color at x {x}");
        let d = fb.depth_at(x, 3).unwrap();
        assert_eq!(d < 0.9, kept, "depth at x {x}: {d}");
    }
}

#[test]
fn fog_state_queries_and_errors() {
    let mut c = ctx();
    assert_eq!(c.get(gl::FOG_MODE).unwrap().to_ints(), vec![gl::EXP as i32]);
    assert_eq!(c.get(gl::FOG_DENSITY).unwrap(), GetValue::Float(vec![1.0]));
    assert_eq!(c.get(gl::FOG_END).unwrap(), GetValue::Float(vec![1.0]));
    assert_eq!(
        c.get(gl::FOG_COORD_SRC).unwrap().to_ints(),
        vec![gl::FRAGMENT_DEPTH as i32]
    );
    c.fog(gl::FOG_MODE, &[gl::LINEAR as f32]).unwrap();
    c.fog(gl::FOG_START, &[-2.0]).unwrap();
    c.fog(gl::FOG_COLOR, &[0.5, 2.0, -1.0, 0.25]).unwrap();
    c.fog(gl::FOG_COORD_SRC, &[gl::FOG_COORD as f32]).unwrap();
    assert_eq!(
        c.get(gl::FOG_MODE).unwrap().to_ints(),
        vec![gl::LINEAR as i32]
    );
    assert_eq!(c.get(gl::FOG_START).unwrap(), GetValue::Float(vec![-2.0]));
    assert_eq!(
        c.get(gl::FOG_COLOR).unwrap(),
        GetValue::Normalized(vec![0.5, 1.0, 0.0, 0.25])
    );
    assert_eq!(
        c.get(gl::FOG_COORD_SRC).unwrap().to_ints(),
        vec![gl::FOG_COORD as i32]
    );
    // Errors change nothing.
    assert_eq!(c.fog(gl::FOG_DENSITY, &[-1.0]), Err(GlError::InvalidValue));
    assert_eq!(
        c.fog(gl::FOG_MODE, &[gl::LINEAR as f32 + 0.5]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.fog(gl::FOG_MODE, &[gl::FOG as f32]),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.fog(gl::LIGHTING, &[1.0]), Err(GlError::InvalidEnum));
    assert_eq!(c.fog(gl::FOG_COORD_SRC, &[0.0]), Err(GlError::InvalidEnum));
    assert_eq!(c.get(gl::FOG_DENSITY).unwrap(), GetValue::Float(vec![1.0]));
    assert_eq!(
        c.get(gl::FOG_MODE).unwrap().to_ints(),
        vec![gl::LINEAR as i32]
    );
    c.enable(gl::FOG).unwrap();
    assert_eq!(c.is_enabled(gl::FOG), Ok(true));
    c.fog_coord(3.5);
    assert_eq!(
        c.get(gl::CURRENT_FOG_COORD).unwrap(),
        GetValue::Float(vec![3.5])
    );
    c.begin(gl::POINTS).unwrap();
    assert_eq!(c.fog(gl::FOG_START, &[0.0]), Err(GlError::InvalidOperation));
    c.end().unwrap();
}
