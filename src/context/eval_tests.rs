//! Evaluators through the Rust API, against values computed by hand from the Bernstein
//! form (GL 1.5 section 5.1); the vertices are read back through feedback.

use super::*;
use crate::gl_enums as gl;

/// A 100 x 100 context with glOrtho(0, 100, 0, 100, -1, 1), in feedback mode (3D color).
fn ctx() -> Context {
    let mut c = Context::new(ContextConfig::new(100, 100));
    c.matrix_mode(gl::PROJECTION).unwrap();
    c.ortho(0.0, 100.0, 0.0, 100.0, -1.0, 1.0).unwrap();
    c.matrix_mode(gl::MODELVIEW).unwrap();
    c.feedback_buffer(4096, gl::_3D_COLOR, 1).unwrap();
    c.render_mode(gl::FEEDBACK).unwrap();
    c
}

/// The fed-back points: (x, y, color).
fn points(c: &mut Context) -> Vec<([f32; 2], [f32; 4])> {
    let (_, out) = c.render_mode(gl::RENDER).unwrap();
    let Some(ModeOutput::Feedback(_, v)) = out else {
        panic!("{out:?}")
    };
    v.chunks(8)
        .map(|p| {
            assert_eq!(p[0], gl::POINT_TOKEN as f32);
            ([p[1], p[2]], [p[4], p[5], p[6], p[7]])
        })
        .collect()
}

fn close(a: [f32; 2], b: [f32; 2]) -> bool {
    (a[0] - b[0]).abs() < 1e-3 && (a[1] - b[1]).abs() < 1e-3
}

#[test]
fn a_cubic_curve_at_grid_points() {
    let mut c = ctx();
    // Control points 0, 30, 60, 90 in x with y 0, 90, 0, 90 on the domain [2, 4].
    let ctrl = [
        0.0, 0.0, 0.0, 30.0, 90.0, 0.0, 60.0, 0.0, 0.0, 90.0, 90.0, 0.0,
    ];
    c.map(gl::MAP1_VERTEX_3, [2.0, 4.0], 3, 4, [0.0, 1.0], 0, 1, &ctrl)
        .unwrap();
    c.enable(gl::MAP1_VERTEX_3).unwrap();
    c.map_grid((4, [2.0, 4.0]), None).unwrap();
    c.eval_mesh1(gl::POINT, 0, 4).unwrap();
    let got = points(&mut c);
    // B(t) = (1-t)^3 P0 + 3t(1-t)^2 P1 + 3t^2(1-t) P2 + t^3 P3.
    let want = [0.0f32, 0.25, 0.5, 0.75, 1.0].map(|t| {
        let s = 1.0 - t;
        let b = [s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t];
        [
            b[1] * 30.0 + b[2] * 60.0 + b[3] * 90.0,
            b[1] * 90.0 + b[3] * 90.0,
        ]
    });
    assert_eq!(got.len(), 5);
    for (g, w) in got.iter().zip(want) {
        assert!(close(g.0, w), "{g:?} {w:?}");
    }
}

#[test]
fn a_color_map_colors_the_vertex_but_not_the_current_color() {
    let mut c = ctx();
    c.map(
        gl::MAP1_VERTEX_3,
        [0.0, 1.0],
        3,
        2,
        [0.0, 1.0],
        0,
        1,
        &[10.0, 10.0, 0.0, 50.0, 10.0, 0.0],
    )
    .unwrap();
    c.map(
        gl::MAP1_COLOR_4,
        [0.0, 1.0],
        4,
        2,
        [0.0, 1.0],
        0,
        1,
        &[1.0, 0.0, 0.0, 1.0, 0.0, 0.0, 1.0, 1.0],
    )
    .unwrap();
    c.enable(gl::MAP1_VERTEX_3).unwrap();
    c.enable(gl::MAP1_COLOR_4).unwrap();
    c.color4f(0.0, 1.0, 0.0, 1.0);
    c.begin(gl::POINTS).unwrap();
    c.eval_coord(0.25, None);
    c.end().unwrap();
    let got = points(&mut c);
    assert!(close(got[0].0, [20.0, 10.0]), "{got:?}");
    assert_eq!(got[0].1, [0.75, 0.0, 0.25, 1.0]);
    assert_eq!(c.current().color, glam::Vec4::new(0.0, 1.0, 0.0, 1.0));
}

#[test]
fn without_a_vertex_map_nothing_is_drawn() {
    let mut c = ctx();
    c.begin(gl::POINTS).unwrap();
    c.eval_coord(0.5, None);
    c.eval_coord(0.5, Some(0.5));
    c.end().unwrap();
    assert!(points(&mut c).is_empty());
}

#[test]
fn a_bilinear_patch_and_its_grid() {
    let mut c = ctx();
    // Corners (10,10) (90,10) along u, (10,50) (90,90) at v = 1.
    let ctrl = [
        10.0, 10.0, 0.0, 10.0, 50.0, 0.0, 90.0, 10.0, 0.0, 90.0, 90.0, 0.0,
    ];
    c.map(gl::MAP2_VERTEX_3, [0.0, 1.0], 6, 2, [0.0, 1.0], 3, 2, &ctrl)
        .unwrap();
    c.enable(gl::MAP2_VERTEX_3).unwrap();
    c.map_grid((2, [0.0, 1.0]), Some((2, [0.0, 1.0]))).unwrap();
    c.begin(gl::POINTS).unwrap();
    c.eval_point(1, Some(1));
    c.eval_point(2, Some(2));
    c.end().unwrap();
    let got = points(&mut c);
    // Bilinear: at (0.5, 0.5) the mean of the corners.
    assert!(close(got[0].0, [50.0, 40.0]), "{got:?}");
    assert!(close(got[1].0, [90.0, 90.0]), "{got:?}");
}

#[test]
fn map_errors_and_queries() {
    let mut c = Context::new(ContextConfig::new(8, 8));
    let p = [0.0f32; 32];
    let m = |c: &mut Context, t, u: [f32; 2], s, o| c.map(t, u, s, o, [0.0, 1.0], 0, 1, &p);
    assert_eq!(
        m(&mut c, gl::TEXTURE_2D, [0.0, 1.0], 3, 2),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(
        m(&mut c, gl::MAP1_VERTEX_3, [1.0, 1.0], 3, 2),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        m(&mut c, gl::MAP1_VERTEX_3, [0.0, 1.0], 2, 2),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        m(&mut c, gl::MAP1_VERTEX_3, [0.0, 1.0], 3, 0),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        m(&mut c, gl::MAP1_VERTEX_3, [0.0, 1.0], 3, 31),
        Err(GlError::InvalidValue)
    );
    // Too few points for the stride and order.
    assert_eq!(
        m(&mut c, gl::MAP1_VERTEX_4, [0.0, 1.0], 8, 5),
        Err(GlError::InvalidValue)
    );
    assert_eq!(
        c.map_grid((0, [0.0, 1.0]), None),
        Err(GlError::InvalidValue)
    );
    assert_eq!(c.eval_mesh1(gl::FILL, 0, 1), Err(GlError::InvalidEnum));
    assert_eq!(
        c.eval_mesh2(gl::POLYGON, 0, 1, 0, 1),
        Err(GlError::InvalidEnum)
    );
    // The initial maps: order 1, domain [0, 1], the current values' initial values.
    assert_eq!(c.get_map(gl::MAP1_COLOR_4, gl::COEFF).unwrap(), [1.0; 4]);
    assert_eq!(
        c.get_map(gl::MAP2_NORMAL, gl::COEFF).unwrap(),
        [0.0, 0.0, 1.0]
    );
    assert_eq!(c.get_map(gl::MAP2_VERTEX_3, gl::ORDER).unwrap(), [1.0, 1.0]);
    m(&mut c, gl::MAP1_TEXTURE_COORD_2, [2.0, 3.0], 4, 3).unwrap();
    assert_eq!(
        c.get_map(gl::MAP1_TEXTURE_COORD_2, gl::ORDER).unwrap(),
        [3.0]
    );
    assert_eq!(
        c.get_map(gl::MAP1_TEXTURE_COORD_2, gl::DOMAIN).unwrap(),
        [2.0, 3.0]
    );
    assert_eq!(
        c.get_map(gl::MAP1_TEXTURE_COORD_2, gl::COEFF)
            .unwrap()
            .len(),
        6
    );
    assert_eq!(
        c.get_map(gl::MAP1_VERTEX_3, 0xdead),
        Err(GlError::InvalidEnum)
    );
    assert_eq!(c.get(gl::MAX_EVAL_ORDER).unwrap().to_ints(), [30]);
    c.enable(gl::AUTO_NORMAL).unwrap();
    assert!(c.is_enabled(gl::AUTO_NORMAL).unwrap());
    // GL_EVAL_BIT puts back the enables and grids, not the maps.
    c.push_attrib(gl::EVAL_BIT).unwrap();
    c.disable(gl::AUTO_NORMAL).unwrap();
    c.map_grid((5, [0.0, 2.0]), None).unwrap();
    m(&mut c, gl::MAP1_TEXTURE_COORD_2, [2.0, 3.0], 4, 4).unwrap();
    c.pop_attrib().unwrap();
    assert!(c.is_enabled(gl::AUTO_NORMAL).unwrap());
    assert_eq!(c.get(gl::MAP1_GRID_SEGMENTS).unwrap().to_ints(), [1]);
    assert_eq!(
        c.get_map(gl::MAP1_TEXTURE_COORD_2, gl::ORDER).unwrap(),
        [4.0]
    );
}
