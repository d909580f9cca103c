//! GL entry points of the pixel path: raster position (glRasterPos, glWindowPos), glBitmap,
//! glDrawPixels, glCopyPixels, pixel transfer (glPixelTransfer, glPixelMap, glPixelZoom).
//! C pointers to images become slices of the length [`crate::pixel::image_size`] gives.

// The entry points are written uniformly over every C type, so some casts are from a type
// to itself.
#![allow(clippy::unnecessary_cast)]

use std::ffi::c_void;

use super::{cmd, cmd_client_data, entry, read_array, slice, slice_mut, with_ctx};
use crate::context::MapType;

entry! {
    fn glRasterPos2s(x: i16, y: i16) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, 0.0, 1.0));
    }
    fn glRasterPos2sv(v: *const i16) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i16, 2>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glRasterPos2i(x: i32, y: i32) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, 0.0, 1.0));
    }
    fn glRasterPos2iv(v: *const i32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i32, 2>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glRasterPos2f(x: f32, y: f32) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, 0.0, 1.0));
    }
    fn glRasterPos2fv(v: *const f32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f32, 2>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glRasterPos2d(x: f64, y: f64) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, 0.0, 1.0));
    }
    fn glRasterPos2dv(v: *const f64) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f64, 2>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, 0.0, 1.0));
        }
    }
    fn glRasterPos3s(x: i16, y: i16, z: i16) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, 1.0));
    }
    fn glRasterPos3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glRasterPos3i(x: i32, y: i32, z: i32) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, 1.0));
    }
    fn glRasterPos3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glRasterPos3f(x: f32, y: f32, z: f32) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, 1.0));
    }
    fn glRasterPos3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glRasterPos3d(x: f64, y: f64, z: f64) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, 1.0));
    }
    fn glRasterPos3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, 1.0));
        }
    }
    fn glRasterPos4s(x: i16, y: i16, z: i16, w: i16) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, w as f32));
    }
    fn glRasterPos4sv(v: *const i16) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i16, 4>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glRasterPos4i(x: i32, y: i32, z: i32, w: i32) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, w as f32));
    }
    fn glRasterPos4iv(v: *const i32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<i32, 4>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glRasterPos4f(x: f32, y: f32, z: f32, w: f32) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, w as f32));
    }
    fn glRasterPos4fv(v: *const f32) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f32, 4>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glRasterPos4d(x: f64, y: f64, z: f64, w: f64) {
        cmd(move |c| c.raster_pos(x as f32, y as f32, z as f32, w as f32));
    }
    fn glRasterPos4dv(v: *const f64) {
        // SAFETY: GL requires v to point at 4 values.
        if let Some(v) = unsafe { read_array::<f64, 4>(v) } {
            cmd(move |c| c.raster_pos(v[0] as f32, v[1] as f32, v[2] as f32, v[3] as f32));
        }
    }
    fn glWindowPos2s(x: i16, y: i16) {
        cmd(move |c| c.window_pos(x as f32, y as f32, 0.0));
    }
    fn glWindowPos2sv(v: *const i16) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i16, 2>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, 0.0));
        }
    }
    fn glWindowPos2i(x: i32, y: i32) {
        cmd(move |c| c.window_pos(x as f32, y as f32, 0.0));
    }
    fn glWindowPos2iv(v: *const i32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<i32, 2>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, 0.0));
        }
    }
    fn glWindowPos2f(x: f32, y: f32) {
        cmd(move |c| c.window_pos(x as f32, y as f32, 0.0));
    }
    fn glWindowPos2fv(v: *const f32) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f32, 2>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, 0.0));
        }
    }
    fn glWindowPos2d(x: f64, y: f64) {
        cmd(move |c| c.window_pos(x as f32, y as f32, 0.0));
    }
    fn glWindowPos2dv(v: *const f64) {
        // SAFETY: GL requires v to point at 2 values.
        if let Some(v) = unsafe { read_array::<f64, 2>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, 0.0));
        }
    }
    fn glWindowPos3s(x: i16, y: i16, z: i16) {
        cmd(move |c| c.window_pos(x as f32, y as f32, z as f32));
    }
    fn glWindowPos3sv(v: *const i16) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i16, 3>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, v[2] as f32));
        }
    }
    fn glWindowPos3i(x: i32, y: i32, z: i32) {
        cmd(move |c| c.window_pos(x as f32, y as f32, z as f32));
    }
    fn glWindowPos3iv(v: *const i32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<i32, 3>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, v[2] as f32));
        }
    }
    fn glWindowPos3f(x: f32, y: f32, z: f32) {
        cmd(move |c| c.window_pos(x as f32, y as f32, z as f32));
    }
    fn glWindowPos3fv(v: *const f32) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f32, 3>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, v[2] as f32));
        }
    }
    fn glWindowPos3d(x: f64, y: f64, z: f64) {
        cmd(move |c| c.window_pos(x as f32, y as f32, z as f32));
    }
    fn glWindowPos3dv(v: *const f64) {
        // SAFETY: GL requires v to point at 3 values.
        if let Some(v) = unsafe { read_array::<f64, 3>(v) } {
            cmd(move |c| c.window_pos(v[0] as f32, v[1] as f32, v[2] as f32));
        }
    }
    fn glBitmap(width: i32, height: i32, xorig: f32, yorig: f32, xmove: f32, ymove: f32, bitmap: *const u8) {
        let extent = move |c: &crate::context::Context| {
            crate::pixel::image_size(
                &c.unpack_store().without_images(),
                width,
                height,
                1,
                crate::gl::COLOR_INDEX,
                crate::gl::BITMAP,
            )
        };
        // SAFETY: GL requires bitmap (when not null) to hold the image the unpack
        // parameters describe, the bytes `extent` computes.
        unsafe {
            cmd_client_data(bitmap, extent, move |c, data| {
                c.bitmap(width, height, xorig, yorig, xmove, ymove, data)
            })
        }
    }
    fn glDrawPixels(width: i32, height: i32, format: u32, ty: u32, pixels: *const c_void) {
        let extent = move |c: &crate::context::Context| c.draw_pixels_size(width, height, format, ty);
        // SAFETY: GL requires pixels to hold the image the unpack parameters describe,
        // the bytes `extent` computes (null: an empty image, GL_INVALID_VALUE).
        unsafe {
            cmd_client_data(pixels.cast::<u8>(), extent, move |c, data| {
                c.draw_pixels(width, height, format, ty, data.unwrap_or(&[]))
            })
        }
    }
    fn glCopyPixels(x: i32, y: i32, width: i32, height: i32, ty: u32) {
        cmd(move |c| c.copy_pixels(x, y, width, height, ty));
    }
    fn glPixelZoom(xfactor: f32, yfactor: f32) {
        cmd(move |c| c.pixel_zoom(xfactor, yfactor));
    }
    fn glPixelTransferf(pname: u32, param: f32) {
        cmd(move |c| c.pixel_transfer(pname, param));
    }
    fn glPixelTransferi(pname: u32, param: i32) {
        cmd(move |c| c.pixel_transfer(pname, param as f32));
    }
    fn glPixelMapfv(map: u32, mapsize: i32, values: *const f32) {
        // SAFETY: GL requires values to point at mapsize values.
        let v = unsafe { slice(values, mapsize.max(0) as usize) };
        let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        cmd(move |c| c.pixel_map(map, MapType::Float, &v));
    }
    fn glPixelMapuiv(map: u32, mapsize: i32, values: *const u32) {
        // SAFETY: GL requires values to point at mapsize values.
        let v = unsafe { slice(values, mapsize.max(0) as usize) };
        let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        cmd(move |c| c.pixel_map(map, MapType::UInt, &v));
    }
    fn glPixelMapusv(map: u32, mapsize: i32, values: *const u16) {
        // SAFETY: GL requires values to point at mapsize values.
        let v = unsafe { slice(values, mapsize.max(0) as usize) };
        let v: Vec<f64> = v.iter().map(|&x| x as f64).collect();
        cmd(move |c| c.pixel_map(map, MapType::UShort, &v));
    }
    fn glGetPixelMapfv(map: u32, values: *mut f32) {
        get_map(map, MapType::Float, values, |v| v as f32);
    }
    fn glGetPixelMapuiv(map: u32, values: *mut u32) {
        get_map(map, MapType::UInt, values, |v| v as u32);
    }
    fn glGetPixelMapusv(map: u32, values: *mut u16) {
        get_map(map, MapType::UShort, values, |v| v as u16);
    }
}

/// glGetPixelMap*: writes the map's values, converted, to `dst` (room for the map's size).
fn get_map<T: Copy>(map: u32, ty: MapType, dst: *mut T, conv: impl Fn(f64) -> T) {
    with_ctx(|c| {
        let r = c.get_pixel_map(map, ty);
        if let Some(values) = c.record(r) {
            let values: Vec<T> = values.into_iter().map(&conv).collect();
            // SAFETY: GL requires dst to have room for the map's size, values.len().
            if let Some(out) = unsafe { slice_mut(dst, values.len()) } {
                out.copy_from_slice(&values);
            }
        }
    });
}
