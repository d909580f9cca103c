//! The stencil buffer, the accumulation buffer and occlusion queries through the Rust
//! API: pixels and counts computed by hand, state queries, and the spec's errors.

use super::*;
use crate::gl_enums as gl;

/// A 20 x 10 context with the buffers asked for, pixel-exact 2D (glOrtho(0, w, 0, h)).
fn ctx(stencil: bool, accum: bool) -> Context {
    let mut c = Context::new(ContextConfig {
        stencil,
        accum,
        ..ContextConfig::new(20, 10)
    });
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, 20.0, 0.0, 10.0, -1.0, 1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c
}

fn pixel(c: &mut Context, x: u32, y: u32) -> [u8; 4] {
    c.framebuffer().pixel(x, y)
}

fn ints(c: &mut Context, pname: u32) -> Vec<i32> {
    c.get(pname).unwrap().to_ints()
}

#[test]
fn stencil_masks_a_later_draw() {
    let mut c = ctx(true, false);
    assert_eq!(ints(&mut c, gl::STENCIL_BITS), [8]);
    c.clear_stencil(0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
        .unwrap();
    c.enable(gl::STENCIL_TEST).unwrap();
    // Pass 1: write 1 where x in [0, 10), colors off.
    c.stencil_func(gl::ALWAYS, 1, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
    c.color_mask(false, false, false, false).unwrap();
    c.rect(0.0, 0.0, 10.0, 10.0).unwrap();
    // Pass 2: a full-window red rect only where the stencil is 1.
    c.color_mask(true, true, true, true).unwrap();
    c.stencil_func(gl::EQUAL, 1, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR).unwrap();
    c.color3f(1.0, 0.0, 0.0);
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(pixel(&mut c, 9, 5), [255, 0, 0, 255]);
    assert_eq!(pixel(&mut c, 10, 5)[..3], [0, 0, 0]);
    let s = c.read_stencil(8, 0, 4, 1).unwrap();
    assert_eq!(s, [2, 2, 0, 0]);
    // Points and lines take the same test (general path).
    c.stencil_func(gl::EQUAL, 2, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::ZERO).unwrap();
    c.color3f(0.0, 1.0, 0.0);
    c.begin(gl::POINTS).unwrap();
    c.vertex2f(3.5, 3.5); // stencil 2: drawn, becomes 0
    c.vertex2f(13.5, 3.5); // stencil 0: not drawn
    c.end().unwrap();
    c.begin(gl::LINES).unwrap();
    c.vertex2f(0.0, 7.5);
    c.vertex2f(20.0, 7.5);
    c.end().unwrap();
    assert_eq!(pixel(&mut c, 3, 3), [0, 255, 0, 255]);
    assert_eq!(pixel(&mut c, 13, 3)[..3], [0, 0, 0]);
    assert_eq!(pixel(&mut c, 5, 7), [0, 255, 0, 255]);
    assert_eq!(pixel(&mut c, 15, 7)[..3], [0, 0, 0]);
    assert_eq!(c.read_stencil(2, 3, 3, 1).unwrap(), [2, 0, 2]);
    assert_eq!(c.read_stencil(9, 7, 2, 1).unwrap(), [0, 0]);
}

#[test]
fn stencil_op_on_depth_fail_and_pass() {
    let mut c = ctx(true, false);
    c.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
        .unwrap();
    c.enable(gl::DEPTH_TEST).unwrap();
    // A near rect over the left half (z = 0.5 in window depth 0.25).
    c.begin(gl::QUADS).unwrap();
    for (x, y) in [(0.0, 0.0), (10.0, 0.0), (10.0, 10.0), (0.0, 10.0)] {
        c.vertex3f(x, y, 0.5); // eye z 0.5: window depth 0.25
    }
    c.end().unwrap();
    c.enable(gl::STENCIL_TEST).unwrap();
    c.stencil_func(gl::ALWAYS, 0, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::INVERT, gl::INCR_WRAP).unwrap();
    c.stencil_mask(0x0F).unwrap();
    // A farther full rect: depth fails on the left (INVERT, low bits only), passes on
    // the right (INCR_WRAP).
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(c.read_stencil(9, 0, 2, 1).unwrap(), [0x0F, 1]);
    // DECR_WRAP from 0 through the mask 0x0F: 0xFF & 0x0F.
    c.stencil_op(gl::DECR_WRAP, gl::DECR_WRAP, gl::DECR_WRAP)
        .unwrap();
    c.stencil_mask(0xFF).unwrap();
    c.disable(gl::DEPTH_TEST).unwrap();
    c.stencil_func(gl::NOTEQUAL, 0, 0xFF).unwrap();
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    // 0x0F -> 0x0E (passes), 1 -> 0.
    assert_eq!(c.read_stencil(9, 0, 2, 1).unwrap(), [0x0E, 0]);
    // Stencil fails now on the right (0 == 0): DECR_WRAP: 0xFF.
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(c.read_stencil(9, 0, 2, 1).unwrap(), [0x0D, 0xFF]);
}

#[test]
fn stencil_clear_is_scissored_and_masked() {
    let mut c = ctx(true, false);
    c.clear_stencil(0x1F0).unwrap(); // low 8 bits: 0xF0
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.scissor(5, 2, 3, 4).unwrap();
    c.stencil_mask(0x3C).unwrap();
    c.clear_stencil(0x0F).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    // Inside: (0xF0 & !0x3C) | (0x0F & 0x3C) = 0xC0 | 0x0C = 0xCC.
    assert_eq!(
        c.read_stencil(4, 2, 5, 1).unwrap(),
        [0xF0, 0xCC, 0xCC, 0xCC, 0xF0]
    );
    assert_eq!(c.read_stencil(5, 6, 1, 1).unwrap(), [0xF0]);
    assert_eq!(c.read_stencil(5, 5, 1, 1).unwrap(), [0xCC]);
    // A read partly outside the window reads 0 there.
    assert_eq!(c.read_stencil(-1, 9, 2, 2).unwrap(), [0, 0xF0, 0, 0]);
}

#[test]
fn without_a_stencil_buffer_the_test_passes() {
    let mut c = ctx(false, false);
    assert_eq!(ints(&mut c, gl::STENCIL_BITS), [0]);
    c.enable(gl::STENCIL_TEST).unwrap();
    assert!(c.is_enabled(gl::STENCIL_TEST).unwrap());
    c.stencil_func(gl::NEVER, 0, 0xFF).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.color3f(0.0, 0.0, 1.0);
    c.rect(0.0, 0.0, 20.0, 10.0).unwrap();
    assert_eq!(pixel(&mut c, 4, 4), [0, 0, 255, 255]);
    assert_eq!(c.read_stencil(0, 0, 1, 1), Err(GlError::InvalidOperation));
}

#[test]
fn stencil_state_queries_and_errors() {
    let mut c = ctx(true, false);
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::ALWAYS as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_VALUE_MASK), [-1]);
    assert_eq!(ints(&mut c, gl::STENCIL_WRITEMASK), [-1]);
    assert_eq!(ints(&mut c, gl::STENCIL_REF), [0]);
    assert_eq!(ints(&mut c, gl::STENCIL_FAIL), [gl::KEEP as i32]);
    assert!(!c.get(gl::STENCIL_TEST).unwrap().to_bools()[0]);
    c.stencil_func(gl::GEQUAL, 300, 0x7F).unwrap();
    c.stencil_op(gl::INCR_WRAP, gl::DECR, gl::INVERT).unwrap();
    c.stencil_mask(0x35).unwrap();
    c.clear_stencil(77).unwrap();
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::GEQUAL as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_REF), [255]); // clamped to 2^8 - 1
    assert_eq!(ints(&mut c, gl::STENCIL_VALUE_MASK), [0x7F]);
    assert_eq!(ints(&mut c, gl::STENCIL_WRITEMASK), [0x35]);
    assert_eq!(ints(&mut c, gl::STENCIL_FAIL), [gl::INCR_WRAP as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_PASS_DEPTH_FAIL), [gl::DECR as i32]);
    assert_eq!(
        ints(&mut c, gl::STENCIL_PASS_DEPTH_PASS),
        [gl::INVERT as i32]
    );
    assert_eq!(ints(&mut c, gl::STENCIL_CLEAR_VALUE), [77]);
    // Bad enums change nothing.
    assert_eq!(c.stencil_func(0x1234, 1, 1), Err(GlError::InvalidEnum));
    assert_eq!(
        c.stencil_op(gl::KEEP, gl::KEEP, gl::ADD),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.stencil_op(gl::NEVER, gl::KEEP, gl::KEEP),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(ints(&mut c, gl::STENCIL_FUNC), [gl::GEQUAL as i32]);
    assert_eq!(ints(&mut c, gl::STENCIL_VALUE_MASK), [0x7F]);
    assert_eq!(ints(&mut c, gl::STENCIL_FAIL), [gl::INCR_WRAP as i32]);
    assert_eq!(
        ints(&mut c, gl::STENCIL_PASS_DEPTH_PASS),
        [gl::INVERT as i32]
    );
    // glIndexMask: accepted, no effect; GL_DITHER accepted.
    c.index_mask(0).unwrap();
    c.enable(gl::DITHER).unwrap();
    c.disable(gl::DITHER).unwrap();
    // Between glBegin and glEnd.
    c.begin(gl::POINTS).unwrap();
    assert_eq!(
        c.stencil_func(gl::LESS, 0, 0),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.stencil_mask(0), Err(GlError::InvalidOperation));
    assert_eq!(c.clear_stencil(0), Err(GlError::InvalidOperation));
    assert_eq!(c.index_mask(0), Err(GlError::InvalidOperation));
    assert_eq!(c.accum(gl::LOAD, 1.0), Err(GlError::InvalidOperation));
    assert_eq!(
        c.begin_query(gl::SAMPLES_PASSED, 1),
        Err(GlError::InvalidOperation)
    );
    c.end().unwrap();
    assert_eq!(ints(&mut c, gl::STENCIL_WRITEMASK), [0x35]);
}

#[test]
fn accum_load_accum_return_with_known_colors() {
    let mut c = ctx(false, true);
    assert_eq!(ints(&mut c, gl::ACCUM_RED_BITS), [16]);
    assert_eq!(ints(&mut c, gl::ACCUM_ALPHA_BITS), [16]);
    // Color (0.4, 0.8, 0.2) loaded at 0.5, then (0.2, 0.2, 1) accumulated at 0.5:
    // 0.3, 0.5, 0.6 (up to 16-bit truncation), returned at 1.
    c.clear_color(0.4, 0.8, 0.2, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.accum(gl::LOAD, 0.5).unwrap();
    c.clear_color(0.2, 0.2, 1.0, 1.0).unwrap();
    c.clear(gl::COLOR_BUFFER_BIT).unwrap();
    c.accum(gl::ACCUM, 0.5).unwrap();
    c.accum(gl::RETURN, 1.0).unwrap();
    let p = pixel(&mut c, 3, 3);
    // 102/255 * 0.5 + 51/255 * 0.5 = 0.3 -> 76.5: the truncated sums give 76 (76.49...).
    assert_eq!(p[..3], [76, 127, 153]);
    // MULT 0.5 then ADD 0.25, RETURN at 0.5 in the scissor box only, red masked off.
    // Stored g: 13106 + 3276 = 16382, halved 8191, + 8191 (0.25 * 32767 truncated) =
    // 16382; returned: 16382 / 32767 * 0.5 * 255 = 63.7 -> 64. b: 3276 + 16383 = 19659,
    // halved 9829, + 8191 = 18020: 70.1 -> 70.
    c.enable(gl::SCISSOR_TEST).unwrap();
    c.scissor(0, 0, 10, 10).unwrap();
    c.accum(gl::MULT, 0.5).unwrap();
    c.accum(gl::ADD, 0.25).unwrap();
    c.color_mask(false, true, true, true).unwrap();
    c.accum(gl::RETURN, 0.5).unwrap();
    let inside = pixel(&mut c, 2, 2);
    let outside = pixel(&mut c, 15, 2);
    assert_eq!(inside[..3], [76, 64, 70]); // red masked
    assert_eq!(outside[..3], [76, 127, 153]);
    // glClear(GL_ACCUM_BUFFER_BIT) within the scissor box.
    c.clear_accum(-2.0, 0.5, 1.0, 1.0).unwrap();
    assert_eq!(
        c.get(gl::ACCUM_CLEAR_VALUE).unwrap().to_doubles(),
        [-1.0, 0.5, 1.0, 1.0]
    );
    c.color_mask(true, true, true, true).unwrap();
    c.clear(gl::ACCUM_BUFFER_BIT).unwrap();
    c.accum(gl::RETURN, 1.0).unwrap();
    assert_eq!(pixel(&mut c, 2, 2)[..3], [0, 127, 255]);
    // Bad op: INVALID_ENUM, nothing changes.
    assert_eq!(c.accum(gl::ZERO, 1.0), Err(GlError::InvalidEnum));
}

#[test]
fn accum_without_a_buffer_is_an_error() {
    let mut c = ctx(false, false);
    assert_eq!(ints(&mut c, gl::ACCUM_GREEN_BITS), [0]);
    assert_eq!(c.accum(gl::ACCUM, 1.0), Err(GlError::InvalidOperation));
    assert_eq!(c.accum(0x9999, 1.0), Err(GlError::InvalidEnum));
    // glClear of a missing accumulation buffer is no error.
    c.clear(gl::ACCUM_BUFFER_BIT).unwrap();
}

#[test]
fn occlusion_query_counts_a_known_rectangle() {
    for threads in [1, 3] {
        let mut c = ctx(true, false);
        c.set_threads(threads);
        let ids = c.gen_queries(2).unwrap();
        assert_eq!(ids.len(), 2);
        assert!(
            !c.is_query(ids[0]).unwrap(),
            "no object before glBeginQuery"
        );
        c.clear(gl::DEPTH_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
            .unwrap();
        c.begin_query(gl::SAMPLES_PASSED, ids[0]).unwrap();
        assert!(c.is_query(ids[0]).unwrap());
        assert_eq!(
            c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY),
            Ok(ids[0] as i32)
        );
        // 7 x 6 pixels, with the color mask off (still counted).
        c.color_mask(false, false, false, false).unwrap();
        c.rect(2.0, 1.0, 9.0, 7.0).unwrap();
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Ok(0));
        // The second query: a 20 x 10 rect behind the first where depth is tested, and
        // only where the stencil (set to 1 by a 5 x 10 rect) is 0.
        c.enable(gl::DEPTH_TEST).unwrap();
        c.rect(2.0, 1.0, 9.0, 7.0).unwrap(); // depth 0.5 written
        c.enable(gl::STENCIL_TEST).unwrap();
        c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
        c.stencil_func(gl::ALWAYS, 1, 0xFF).unwrap();
        c.rect(15.0, 0.0, 20.0, 10.0).unwrap(); // depth 0.5 too
        c.stencil_func(gl::EQUAL, 0, 0xFF).unwrap();
        c.depth_func(gl::LESS).unwrap();
        c.begin_query(gl::SAMPLES_PASSED, ids[1]).unwrap();
        c.rect(0.0, 0.0, 20.0, 10.0).unwrap(); // same depth: LESS fails on the 42 pixels
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        // 200 - 50 (stencil) - 42 (depth) = 108.
        assert_eq!(c.get_query_object(ids[1], gl::QUERY_RESULT), Ok(108));
        assert_eq!(
            c.get_query_object(ids[0], gl::QUERY_RESULT_AVAILABLE),
            Ok(1)
        );
        assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), Ok(42));
        // A query begun again starts from 0.
        c.begin_query(gl::SAMPLES_PASSED, ids[0]).unwrap();
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        assert_eq!(c.get_query_object(ids[0], gl::QUERY_RESULT), Ok(0));
        c.delete_queries(&ids).unwrap();
        assert!(!c.is_query(ids[1]).unwrap());
    }
}

#[test]
fn query_errors() {
    let mut c = ctx(false, false);
    assert_eq!(c.gen_queries(-1), Err(GlError::InvalidValue));
    let ids = c.gen_queries(1).unwrap();
    let id = ids[0];
    assert_eq!(c.begin_query(gl::TEXTURE_2D, id), Err(GlError::InvalidEnum));
    assert_eq!(
        c.begin_query(gl::SAMPLES_PASSED, 0),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.end_query(gl::SAMPLES_PASSED),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(c.end_query(gl::ALWAYS), Err(GlError::InvalidEnum));
    // Not yet an object.
    assert_eq!(
        c.get_query_object(id, gl::QUERY_RESULT),
        Err(GlError::InvalidOperation)
    );
    c.begin_query(gl::SAMPLES_PASSED, id).unwrap();
    // One active query at a time; the active one's result cannot be read.
    assert_eq!(
        c.begin_query(gl::SAMPLES_PASSED, id + 1),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.get_query_object(id, gl::QUERY_RESULT),
        Err(GlError::InvalidOperation)
    );
    assert_eq!(
        c.get_query(gl::SAMPLES_PASSED, gl::QUERY_RESULT),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.get_query(gl::DEPTH_TEST, gl::CURRENT_QUERY),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        c.get_query(gl::SAMPLES_PASSED, gl::QUERY_COUNTER_BITS),
        Ok(64)
    );
    c.rect(0.0, 0.0, 4.0, 4.0).unwrap();
    c.end_query(gl::SAMPLES_PASSED).unwrap();
    assert_eq!(
        c.get_query_object(id, gl::CURRENT_QUERY),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.get_query_object(id, gl::QUERY_RESULT), Ok(16));
    assert_eq!(
        c.get_query_object(id + 7, gl::QUERY_RESULT),
        Err(GlError::InvalidOperation)
    );
    // Deleting the active query ends it.
    c.begin_query(gl::SAMPLES_PASSED, id).unwrap();
    c.delete_queries(&[id, 0, 12345]).unwrap();
    assert_eq!(c.get_query(gl::SAMPLES_PASSED, gl::CURRENT_QUERY), Ok(0));
    assert_eq!(
        c.end_query(gl::SAMPLES_PASSED),
        Err(GlError::InvalidOperation)
    );
    // Without a query, untextured rendering keeps the fast spans.
    c.validate();
    assert!(!c.derived.ops.needs_general_fragments());
}

#[test]
fn read_pixels_of_stencil_indices() {
    let mut c = ctx(true, false);
    c.clear_stencil(0xC8).unwrap();
    c.clear(gl::STENCIL_BUFFER_BIT).unwrap();
    c.enable(gl::STENCIL_TEST).unwrap();
    c.stencil_func(gl::ALWAYS, 7, 0xFF).unwrap();
    c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
    c.rect(1.0, 0.0, 2.0, 1.0).unwrap(); // pixel (1, 0): 7
    let mut ub = [0u8; 3];
    c.read_pixels(0, 0, 3, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut ub)
        .unwrap();
    assert_eq!(ub, [0xC8, 7, 0xC8]);
    let mut f = [0u8; 8];
    c.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::FLOAT, &mut f)
        .unwrap();
    assert_eq!(f32::from_ne_bytes(f[..4].try_into().unwrap()), 200.0);
    assert_eq!(f32::from_ne_bytes(f[4..].try_into().unwrap()), 7.0);
    let mut us = [0u8; 4];
    c.read_pixels(0, 0, 2, 1, gl::STENCIL_INDEX, gl::UNSIGNED_SHORT, &mut us)
        .unwrap();
    assert_eq!(us, [200u16.to_ne_bytes(), 7u16.to_ne_bytes()].concat()[..]);
    let mut b = [0u8; 1];
    c.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::BYTE, &mut b)
        .unwrap();
    assert_eq!(b, [0x48]); // 0xC8's low 7 bits
    // Without a stencil buffer: GL_INVALID_OPERATION.
    let mut none = ctx(false, false);
    assert_eq!(
        none.read_pixels(0, 0, 1, 1, gl::STENCIL_INDEX, gl::UNSIGNED_BYTE, &mut b),
        Err(GlError::InvalidOperation)
    );
}

/// Textured triangles (the fast textured span with GL_MODULATE, the general one with
/// GL_DECAL) take the stencil test and count for a query like untextured ones.
#[test]
fn textured_spans_take_the_stencil_test_and_count() {
    for env in [gl::MODULATE, gl::DECAL] {
        let mut c = ctx(true, false);
        let tex = c.gen_textures(1).unwrap()[0];
        c.bind_texture(gl::TEXTURE_2D, tex).unwrap();
        let texels = [0u8, 255, 0, 255].repeat(4); // 2 x 2 green
        c.tex_image(
            2,
            gl::TEXTURE_2D,
            0,
            gl::RGBA as i32,
            [2, 2, 1],
            0,
            gl::RGBA,
            gl::UNSIGNED_BYTE,
            Some(&texels),
        )
        .unwrap();
        c.tex_parameter(
            gl::TEXTURE_2D,
            gl::TEXTURE_MIN_FILTER,
            &[gl::NEAREST as f32],
        )
        .unwrap();
        c.tex_env_param(gl::TEXTURE_ENV, gl::TEXTURE_ENV_MODE, &[env as f32])
            .unwrap();
        c.clear(gl::COLOR_BUFFER_BIT | gl::STENCIL_BUFFER_BIT)
            .unwrap();
        c.enable(gl::STENCIL_TEST).unwrap();
        // Stencil 1 on the left 5 columns.
        c.stencil_func(gl::ALWAYS, 1, 0xFF).unwrap();
        c.stencil_op(gl::KEEP, gl::KEEP, gl::REPLACE).unwrap();
        c.color_mask(false, false, false, false).unwrap();
        c.rect(0.0, 0.0, 5.0, 10.0).unwrap();
        c.color_mask(true, true, true, true).unwrap();
        // A textured full-window quad where the stencil is 1, counted.
        c.enable(gl::TEXTURE_2D).unwrap();
        c.stencil_func(gl::EQUAL, 1, 0xFF).unwrap();
        c.stencil_op(gl::KEEP, gl::KEEP, gl::INCR).unwrap();
        let q = c.gen_queries(1).unwrap()[0];
        c.begin_query(gl::SAMPLES_PASSED, q).unwrap();
        c.color3f(1.0, 1.0, 1.0);
        c.begin(gl::QUADS).unwrap();
        for (s, t, x, y) in [
            (0.0, 0.0, 0.0, 0.0),
            (1.0, 0.0, 20.0, 0.0),
            (1.0, 1.0, 20.0, 10.0),
            (0.0, 1.0, 0.0, 10.0),
        ] {
            c.tex_coord4f(s, t, 0.0, 1.0);
            c.vertex2f(x, y);
        }
        c.end().unwrap();
        c.end_query(gl::SAMPLES_PASSED).unwrap();
        assert_eq!(
            c.get_query_object(q, gl::QUERY_RESULT),
            Ok(50),
            "env {env:#x}"
        );
        assert_eq!(pixel(&mut c, 4, 4)[..3], [0, 255, 0], "env {env:#x}");
        assert_eq!(pixel(&mut c, 5, 4)[..3], [0, 0, 0], "env {env:#x}");
        assert_eq!(c.read_stencil(3, 0, 4, 1).unwrap(), [2, 2, 0, 0]);
    }
}
