//! Offscreen rendering from Rust: the lecture's lit sphere (`c_examples/light_sphere.c`),
//! transcribed call for call to the safe API, no window and no GLUT main loop, written as
//! a PNG (or a PPM, by the name).
//!
//! ```sh
//! cargo run --release --example offscreen -- out.png
//! ```
//!
//! A [`Context`] owns its framebuffer; every GL call is a method (`glLightfv` is
//! [`Context::light`]), GLU functions take the context (`softgl::glu`), and the GLUT shapes
//! are vertex batches ([`softgl::glut::shapes`]) drawn with [`softgl::glut::draw_batches`].

use std::path::PathBuf;

use softgl::{Context, ContextConfig, gl, glu, glut};

/// The lecture's window size.
const SIZE: (u32, u32) = (500, 500);

/// `init()`: light, material model, depth test.
fn init(ctx: &mut Context) -> softgl::GlResult {
    let light_position = [1.0, 1.0, 1.0, 0.0];
    let white_light = [1.0, 1.0, 1.0, 1.0];
    let model_ambient = [0.1, 0.1, 0.1, 1.0];

    ctx.clear_color(0.3, 0.0, 0.0, 0.0)?;
    ctx.shade_model(gl::SMOOTH)?;

    ctx.light(gl::LIGHT0, gl::POSITION, &light_position)?;
    ctx.light(gl::LIGHT0, gl::DIFFUSE, &white_light)?;
    ctx.light(gl::LIGHT0, gl::SPECULAR, &white_light)?;
    ctx.light_model(gl::LIGHT_MODEL_AMBIENT, &model_ambient)?;

    ctx.enable(gl::LIGHTING)?;
    ctx.enable(gl::LIGHT0)?;
    ctx.enable(gl::DEPTH_TEST)
}

/// `reshape(w, h)`: an orthographic view keeping the sphere round.
fn reshape(ctx: &mut Context, w: u32, h: u32) -> softgl::GlResult {
    ctx.viewport(0, 0, w as i32, h as i32)?;
    ctx.matrix_mode(gl::PROJECTION)?;
    ctx.load_identity()?;
    let (w, h) = (f64::from(w), f64::from(h));
    if w <= h {
        ctx.ortho(-1.5, 1.5, -1.5 * h / w, 1.5 * h / w, -10.0, 10.0)?;
    } else {
        ctx.ortho(-1.5 * w / h, 1.5 * w / h, -1.5, 1.5, -10.0, 10.0)?;
    }
    ctx.matrix_mode(gl::MODELVIEW)?;
    ctx.load_identity()
}

/// `display()`: the sphere (`glutSolidSphere(1.0, 20, 16)`).
fn display(ctx: &mut Context) -> softgl::GlResult {
    ctx.clear(gl::COLOR_BUFFER_BIT | gl::DEPTH_BUFFER_BIT)?;
    glut::draw_batches(ctx, &glut::shapes::solid_sphere(1.0, 20, 16))?;
    ctx.finish()
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let path = std::env::args_os()
        .nth(1)
        .map_or_else(|| PathBuf::from("offscreen.png"), PathBuf::from);

    // GLUT_DOUBLE | GLUT_RGB | GLUT_DEPTH, 500 x 500.
    let mut ctx = Context::new(ContextConfig::new(SIZE.0, SIZE.1));
    init(&mut ctx)?;
    reshape(&mut ctx, SIZE.0, SIZE.1)?;
    display(&mut ctx)?;

    // The methods returned every error already; glGetError agrees.
    let code = ctx.get_error();
    if code != gl::NO_ERROR {
        let what = glu::error_string(code).unwrap_or("unknown error");
        return Err(format!("GL error 0x{code:04x}: {what}").into());
    }

    ctx.framebuffer().write_image(&path)?;
    println!(
        "wrote {} ({} x {}, the lecture's light_sphere.c)",
        path.display(),
        SIZE.0,
        SIZE.1
    );
    Ok(())
}
