//! Which drivers and thread counts can live in one process. One test, run in its own
//! process (this file), because Mesa's screens are process-wide state.

mod common;

use common::*;
use minigl::gl::*;
use minigl::Gl;
use minigl_mesa::{Backend, Driver, MesaContext, MesaError, MesaOptions};

fn with_threads(backend: Backend, threads: Option<u32>) -> MesaOptions {
    MesaOptions {
        lp_num_threads: threads,
        ..MesaOptions::new(backend, Driver::Llvmpipe, 32, 32)
    }
}

fn subpixel_bits(gl: &mut MesaContext) -> i32 {
    let mut v = [0];
    gl.get_integerv(GL_SUBPIXEL_BITS, &mut v);
    v[0]
}

fn expect_unavailable(result: Result<MesaContext, MesaError>, what: &str) {
    match result {
        Err(e @ MesaError::DriverUnavailable { .. }) => println!("{what}: {e}"),
        other => panic!("{what}: expected DriverUnavailable, got {other:?}"),
    }
}

#[test]
fn softpipe_first_then_llvmpipe_with_two_thread_counts() {
    let env_before = (
        std::env::var_os("GALLIUM_DRIVER"),
        std::env::var_os("LP_NUM_THREADS"),
    );

    // softpipe as the first driver of the process, on OSMesa (whose screen it fixes).
    let Some(mut soft_os) = context(opts(Backend::OsMesa, Driver::Softpipe, 32, 32)) else {
        return;
    };
    assert_eq!(soft_os.renderer(), "softpipe");
    assert_eq!(subpixel_bits(&mut soft_os), 4);
    expect_unavailable(
        MesaContext::new(opts(Backend::OsMesa, Driver::Llvmpipe, 8, 8)),
        "OSMesa llvmpipe after OSMesa softpipe",
    );
    // A second OSMesa softpipe context is fine.
    let second = MesaContext::new(opts(Backend::OsMesa, Driver::Softpipe, 8, 8));
    assert!(second.is_ok(), "{second:?}");
    drop(second);

    // llvmpipe without rasterizer threads on one EGL display ...
    let threads_at_start = llvmpipe_threads();
    let Some(mut lp0) = context(with_threads(Backend::Egl, Some(0))) else {
        return;
    };
    assert!(lp0.renderer().starts_with("llvmpipe"), "{}", lp0.renderer());
    assert_eq!(lp0.options().lp_num_threads, Some(0));
    lit_scene(&mut lp0, 32, 32);
    let image_lp0 = lp0.read_color();
    assert_eq!(
        llvmpipe_threads(),
        threads_at_start,
        "LP_NUM_THREADS=0 starts no threads"
    );

    // ... and with the default count on the other.
    let mut lp = MesaContext::new(with_threads(Backend::Egl, None)).expect("EGL llvmpipe");
    lit_scene(&mut lp, 32, 32);
    let image_lp = lp.read_color();
    let started = llvmpipe_threads() - threads_at_start;
    let cpus = std::thread::available_parallelism().map_or(1, |n| n.get());
    println!("default llvmpipe screen started {started} rasterizer threads ({cpus} CPUs)");
    assert!(
        started >= 1,
        "the default screen rasterizes on its own threads"
    );
    assert_ne!(lp0.platform(), lp.platform(), "two EGL displays");
    assert_eq!(
        image_lp0, image_lp,
        "the thread count does not change pixels"
    );
    assert_eq!(subpixel_bits(&mut lp), 8);

    // Both EGL displays are busy: a third setting is refused, not crashed on.
    expect_unavailable(
        MesaContext::new(opts(Backend::Egl, Driver::Softpipe, 8, 8)),
        "EGL softpipe with both displays in use",
    );

    // Once a display has no contexts left it is re-initialized for another driver.
    drop(lp0);
    let mut soft_egl = context(opts(Backend::Egl, Driver::Softpipe, 32, 32)).expect("EGL softpipe");
    assert_eq!(soft_egl.renderer(), "softpipe");
    lit_scene(&mut soft_egl, 32, 32);
    lit_scene(&mut soft_os, 32, 32);
    assert_eq!(
        soft_egl.read_color(),
        soft_os.read_color(),
        "softpipe: EGL = OSMesa"
    );
    for reverse in [false, true] {
        let egl = shared_edge_owners(&mut soft_egl, reverse);
        assert!(egl.0.is_one() && egl.1.is_one(), "{egl:?}");
        assert_eq!(
            egl,
            shared_edge_owners(&mut soft_os, reverse),
            "softpipe fill rule: EGL = OSMesa"
        );
    }
    expect_unavailable(
        MesaContext::new(with_threads(Backend::Egl, Some(0))),
        "EGL llvmpipe 0 with softpipe and llvmpipe displays in use",
    );
    drop(soft_egl);
    let mut again =
        MesaContext::new(with_threads(Backend::Egl, Some(0))).expect("llvmpipe 0 again");
    lit_scene(&mut again, 32, 32);
    assert_eq!(
        again.read_color(),
        image_lp,
        "re-initialized display renders the same"
    );
    // The default-thread context kept working through all of this.
    lit_scene(&mut lp, 32, 32);
    assert_eq!(lp.read_color(), image_lp);

    // Re-initializing displays again and again stays stable.
    drop((again, lp, soft_os));
    for round in 0..6 {
        let driver = [Driver::Softpipe, Driver::Llvmpipe][round % 2];
        let mut a = MesaContext::new(opts(Backend::Egl, driver, 16, 16)).expect("round a");
        let mut b = MesaContext::new(MesaOptions {
            lp_num_threads: Some(round as u32 % 3),
            ..opts(Backend::Egl, Driver::Llvmpipe, 16, 16)
        })
        .expect("round b");
        for gl in [&mut a, &mut b] {
            gl.clear_color(1.0, 0.0, 1.0, 1.0);
            gl.clear(GL_COLOR_BUFFER_BIT);
            assert_eq!(&gl.read_color()[..4], &[255, 0, 255, 255]);
        }
        assert!(a.renderer().starts_with(driver.name()));
    }

    let env_after = (
        std::env::var_os("GALLIUM_DRIVER"),
        std::env::var_os("LP_NUM_THREADS"),
    );
    assert_eq!(env_before, env_after, "the environment is restored");
}
