//! Prints what this machine's Mesa offers: renderer, version, subpixel bits, and the
//! cost of creating contexts. `cargo run -p minigl-mesa --example mesa_info`.

use minigl::gl::*;
use minigl::Gl;
use minigl_mesa::{Backend, Driver, MesaContext, MesaOptions};
use std::time::Instant;

fn create(options: MesaOptions) -> Option<MesaContext> {
    let start = Instant::now();
    match MesaContext::new(options) {
        Ok(mut gl) => {
            let ms = start.elapsed().as_secs_f64() * 1e3;
            let mut bits = [0];
            gl.get_integerv(GL_SUBPIXEL_BITS, &mut bits);
            println!(
                "{:?} {} threads {:?} on {}: {:.1} ms; {} / {}; GL_SUBPIXEL_BITS {}",
                options.backend,
                options.driver.name(),
                options.lp_num_threads,
                gl.platform(),
                ms,
                gl.renderer(),
                gl.version(),
                bits[0]
            );
            Some(gl)
        }
        Err(e) => {
            println!("{options:?}: {e}");
            None
        }
    }
}

fn main() {
    let egl = |driver, threads| MesaOptions {
        lp_num_threads: threads,
        ..MesaOptions::new(Backend::Egl, driver, 256, 256)
    };
    let first = create(egl(Driver::Llvmpipe, None));
    let second = create(egl(Driver::Llvmpipe, None));
    drop((first, second));
    // A display without contexts is re-initialized for another driver.
    let soft = create(egl(Driver::Softpipe, None));
    let lp0 = create(egl(Driver::Llvmpipe, Some(0)));
    drop((soft, lp0));
    let os = create(MesaOptions::new(
        Backend::OsMesa,
        Driver::Llvmpipe,
        256,
        256,
    ));
    let os2 = create(MesaOptions::new(
        Backend::OsMesa,
        Driver::Llvmpipe,
        256,
        256,
    ));
    drop((os, os2));
}
