//! Selection and feedback through the Rust API, against values computed by hand from
//! the spec (GL 1.5 sections 5.2, 5.3). tests/select_feedback.rs compares the same
//! machinery with Mesa's; these check what Mesa does differently.

use super::*;
use crate::gl_enums as gl;

/// An 8 x 8 context with glOrtho(0, 8, 0, 8, -1, 1): window z = (1 - z) / 2.
fn ctx() -> Context {
    let mut c = Context::new(ContextConfig::new(8, 8));
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, 8.0, 0.0, 8.0, -1.0, 1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c
}

fn triangle(c: &mut Context, z: f32) {
    c.begin(gl::TRIANGLES).unwrap();
    c.color4f(1.0, 0.0, 0.0, 1.0);
    c.vertex3f(1.0, 1.0, z);
    c.color4f(0.0, 1.0, 0.0, 1.0);
    c.vertex3f(5.0, 1.0, z);
    c.color4f(0.0, 0.0, 1.0, 1.0);
    c.vertex3f(1.0, 5.0, z);
    c.end().unwrap();
}

fn hits(c: &mut Context) -> (i32, Vec<u32>) {
    match c.render_mode(gl::RENDER).unwrap() {
        (n, Some(ModeOutput::Select(_, v))) => (n, v),
        other => panic!("{other:?}"),
    }
}

fn values(c: &mut Context) -> (i32, Vec<f32>) {
    match c.render_mode(gl::RENDER).unwrap() {
        (n, Some(ModeOutput::Feedback(_, v))) => (n, v),
        other => panic!("{other:?}"),
    }
}

#[test]
fn hit_records_hold_names_and_the_depth_range() {
    let mut c = ctx();
    assert_eq!(c.render_mode(gl::SELECT), Err(GlError::InvalidOperation));
    c.select_buffer(64, 1).unwrap();
    c.render_mode(gl::SELECT).unwrap();
    assert_eq!(
        c.get(gl::RENDER_MODE).unwrap().to_ints(),
        [gl::SELECT as i32]
    );
    c.init_names().unwrap();
    c.push_name(7).unwrap();
    // z 0 and z -1: window depths 0.5 and 1.
    triangle(&mut c, 0.0);
    triangle(&mut c, -1.0);
    c.push_name(8).unwrap();
    // A triangle outside the view volume is no hit; neither is a culled one.
    c.translate(100.0, 0.0, 0.0).unwrap();
    triangle(&mut c, 0.0);
    c.load_identity().unwrap();
    c.enable(gl::CULL_FACE).unwrap();
    c.cull_face(gl::FRONT).unwrap();
    triangle(&mut c, 0.0);
    c.disable(gl::CULL_FACE).unwrap();
    c.load_name(9).unwrap();
    // z 1: window depth 0.
    c.raster_pos(2.0, 2.0, 1.0, 1.0).unwrap();
    c.load_name(10).unwrap();
    c.window_pos(1.0, 1.0, 0.75).unwrap();
    let (n, v) = hits(&mut c);
    // 0.5 scales to 2^31 (the scale 2^32 - 1 is 2^32 in single precision, as in Mesa);
    // 1 to 2^32 - 1 (Mesa's conversion overflows to 0); a glWindowPos hit has its depth
    // (Mesa reports 0).
    assert_eq!(n, 3);
    assert_eq!(
        v,
        [
            1,
            2147483648,
            0xffff_ffff,
            7, //
            2,
            0,
            0,
            7,
            9, //
            2,
            3221225472,
            3221225472,
            7,
            10,
        ]
    );
}

#[test]
fn selection_overflow_and_the_name_stack_errors() {
    let mut c = ctx();
    c.select_buffer(5, 1).unwrap();
    c.render_mode(gl::SELECT).unwrap();
    assert_eq!(c.select_buffer(5, 1), Err(GlError::InvalidOperation));
    assert_eq!(c.load_name(1), Err(GlError::InvalidOperation));
    assert_eq!(c.pop_name(), Err(GlError::StackUnderflow));
    for k in 0..64 {
        c.push_name(k).unwrap();
    }
    assert_eq!(c.push_name(64), Err(GlError::StackOverflow));
    assert_eq!(c.get(gl::NAME_STACK_DEPTH).unwrap().to_ints(), [64]);
    c.init_names().unwrap();
    c.push_name(1).unwrap();
    triangle(&mut c, 0.0);
    c.load_name(2).unwrap();
    triangle(&mut c, 0.0);
    // The first record (4 values) fits; the second does not: -1, the buffer full.
    let (n, v) = hits(&mut c);
    assert_eq!(n, -1);
    assert_eq!(v, [1, 2147483648, 2147483648, 1, 1]);
    // In GL_RENDER mode the name commands do nothing, without errors.
    c.load_name(3).unwrap();
    c.pop_name().unwrap();
}

#[test]
fn nothing_is_drawn_outside_render_mode() {
    let mut c = ctx();
    c.select_buffer(16, 1).unwrap();
    c.render_mode(gl::SELECT).unwrap();
    c.clear_color(1.0, 1.0, 1.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    triangle(&mut c, 0.0);
    c.render_mode(gl::RENDER).unwrap();
    assert_eq!(c.framebuffer().pixel(1, 1), [0, 0, 0, 0]);
}

#[test]
fn feedback_of_flat_polygons_lines_points_and_pixels() {
    let mut c = ctx();
    assert_eq!(c.feedback_buffer(100, 0xdead, 1), Err(GlError::InvalidEnum));
    assert_eq!(
        c.feedback_buffer(-1, gl::_3D, 1),
        Err(GlError::InvalidValue)
    );
    c.feedback_buffer(200, gl::_3D_COLOR, 1).unwrap();
    c.render_mode(gl::FEEDBACK).unwrap();
    // Flat shading: every vertex has the provoking (last) vertex's color, as the
    // rasterizer would give them (Mesa feeds back the unflattened colors).
    c.shade_model(gl::FLAT).unwrap();
    triangle(&mut c, 0.0);
    c.shade_model(gl::SMOOTH).unwrap();
    // The stipple restarts at each GL_LINES segment and the first of a strip:
    // GL_LINE_RESET_TOKEN there, GL_LINE_TOKEN after (Mesa gives GL_LINE_TOKEN).
    c.color4f(1.0, 1.0, 1.0, 1.0);
    c.begin(gl::LINE_STRIP).unwrap();
    c.vertex2f(1.0, 1.0);
    c.vertex2f(2.0, 1.0);
    c.vertex2f(2.0, 2.0);
    c.end().unwrap();
    c.begin(gl::LINES).unwrap();
    c.vertex2f(1.0, 1.0);
    c.vertex2f(2.0, 1.0);
    c.end().unwrap();
    c.begin(gl::POINTS).unwrap();
    c.vertex3f(3.0, 4.0, 0.5);
    c.end().unwrap();
    c.raster_pos(6.0, 7.0, 0.0, 1.0).unwrap();
    c.bitmap(0, 0, 0.0, 0.0, 1.0, 0.0, None).unwrap();
    c.pass_through(5.0).unwrap();
    let (n, v) = values(&mut c);
    let (poly, line, reset, point, bitmap, pass) = (
        gl::POLYGON_TOKEN as f32,
        gl::LINE_TOKEN as f32,
        gl::LINE_RESET_TOKEN as f32,
        gl::POINT_TOKEN as f32,
        gl::BITMAP_TOKEN as f32,
        gl::PASS_THROUGH_TOKEN as f32,
    );
    let blue = [0.0, 0.0, 1.0, 1.0];
    let white = [1.0; 4];
    let mut want = vec![poly, 3.0];
    for (x, y) in [(1.0, 1.0), (5.0, 1.0), (1.0, 5.0)] {
        want.extend([x, y, 0.5]);
        want.extend(blue);
    }
    for (token, a, b) in [
        (reset, (1.0, 1.0), (2.0, 1.0)),
        (line, (2.0, 1.0), (2.0, 2.0)),
        (reset, (1.0, 1.0), (2.0, 1.0)),
    ] {
        want.push(token);
        for (x, y) in [a, b] {
            want.extend([x, y, 0.5]);
            want.extend(white);
        }
    }
    want.extend([point, 3.0, 4.0, 0.25]);
    want.extend(white);
    want.extend([bitmap, 6.0, 7.0, 0.5]);
    want.extend(white);
    want.extend([pass, 5.0]);
    assert_eq!(v, want);
    assert_eq!(n, want.len() as i32);
}

#[test]
fn feedback_overflow_fills_the_buffer() {
    let mut c = ctx();
    c.feedback_buffer(7, gl::_2D, 1).unwrap();
    c.render_mode(gl::FEEDBACK).unwrap();
    assert_eq!(
        c.feedback_buffer(7, gl::_2D, 1),
        Err(GlError::InvalidOperation)
    );
    triangle(&mut c, 0.0);
    let (n, v) = values(&mut c);
    assert_eq!(n, -1);
    assert_eq!(v, [gl::POLYGON_TOKEN as f32, 3.0, 1.0, 1.0, 5.0, 1.0, 1.0]);
}

#[test]
fn feedback_texture_coordinates_of_untextured_vertices_are_the_current_ones() {
    let mut c = ctx();
    c.feedback_buffer(64, gl::_4D_COLOR_TEXTURE, 1).unwrap();
    c.render_mode(gl::FEEDBACK).unwrap();
    c.tex_coord4f(0.25, 0.5, 0.75, 2.0);
    c.begin(gl::POINTS).unwrap();
    c.vertex4f(2.0, 2.0, 0.0, 2.0);
    c.end().unwrap();
    let (_, v) = values(&mut c);
    // Window (1, 1) with w 2; color white; the texture coordinates as given.
    assert_eq!(
        v,
        [
            gl::POINT_TOKEN as f32,
            1.0,
            1.0,
            0.5,
            2.0,
            1.0,
            1.0,
            1.0,
            1.0,
            0.25,
            0.5,
            0.75,
            2.0
        ]
    );
}
