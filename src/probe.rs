//! The pixel probe on a [`Context`]: which filled triangle last wrote chosen pixels,
//! with its shader's float colour there before packing, and the triangles that reached
//! setup after clipping ([`crate::pipeline::probe`]). A tool for tracing a difference
//! from a reference renderer to its arithmetic; a context without a probe pays one
//! test per triangle.

use crate::pipeline::probe::Probe;
use crate::Context;
use std::sync::Arc;

impl Context {
    /// Sets a probe of `pixels`, each `(x, y)` with `y` counted from the top row (as
    /// an image shows it; pixels outside the framebuffer are never written), and
    /// returns it to read after drawing (read it after [`Context::to_image`] or
    /// another read, which draws what is pending). Draws are then rasterized at once,
    /// in issue order, with the same bytes. Replaces any probe set before.
    pub fn set_pixel_probe(&mut self, pixels: &[(u32, u32)]) -> Arc<Probe> {
        let h = i64::from(self.fb.height());
        let rows = pixels
            .iter()
            .map(|&(x, y)| (i64::from(x), h - 1 - i64::from(y)))
            .collect();
        let probe = Arc::new(Probe::new(rows));
        self.fb.set_probe(Some(probe.clone()));
        probe
    }

    /// Removes the pixel probe (draws stay at once until
    /// [`Context::set_deferred_rendering`] is called).
    pub fn remove_pixel_probe(&mut self) {
        self.fb.set_probe(None);
    }
}

#[cfg(test)]
mod tests {
    use crate::gl::*;
    use crate::pipeline::probe::Writer;
    use crate::{Context, Gl};

    #[test]
    fn the_probe_names_the_last_triangle_and_its_float_colour() {
        let mut gl = Context::new(16, 16).unwrap();
        let probe = gl.set_pixel_probe(&[(4, 8), (15, 0)]);
        gl.clear(GL_COLOR_BUFFER_BIT);
        gl.shade_model(GL_SMOOTH);
        for (r, g) in [(1.0, 0.0), (0.0, 0.5)] {
            gl.begin(GL_TRIANGLES);
            gl.color3f(r, g, 0.25);
            gl.vertex2f(-1.0, -1.0);
            gl.vertex2f(1.0, -1.0);
            gl.color3f(r, g, 0.75);
            gl.vertex2f(-1.0, 1.0);
            gl.end();
        }
        let image = gl.to_image();
        let writers = probe.writers();
        let Some(Writer::Triangle {
            index,
            color: Some(c),
            ..
        }) = writers[0]
        else {
            panic!("{writers:?} {:?}", probe.triangles());
        };
        assert_eq!(index, 1, "the second triangle drew last");
        assert_eq!((c[0], c[1]), (0.0, 0.5));
        assert!(c[2] > 0.25 && c[2] < 0.75, "{c:?}");
        let px = image.get_pixel(4, 8).0;
        assert_eq!(
            u32::from_le_bytes(px),
            crate::pipeline::fragment::pack_color(c)
        );
        // The top-right corner is outside both triangles: the clear wrote it last.
        assert_eq!(writers[1], Some(Writer::Clear));
        let tris = probe.triangles();
        assert_eq!(tris.len(), 2);
        assert_eq!(tris[1].face, Some(0));
        // Window y counted from the top: the vertex at y = -1 is at the bottom edge.
        assert_eq!(tris[1].window[0][..2], [0.0, 16.0]);
    }
}
