//! The EGL backend: Mesa's `libEGL` (through glvnd), surfaceless, with a pbuffer.
//!
//! Mesa creates one driver screen per initialized EGL display and reads
//! `GALLIUM_DRIVER` and `LP_NUM_THREADS` at `eglInitialize`. This backend uses two
//! displays, `EGL_PLATFORM_SURFACELESS_MESA` and `EGL_PLATFORM_DEVICE_EXT` on Mesa's
//! software device, so two screen settings (e.g. llvmpipe and softpipe) can be live at
//! once. A display whose contexts are all gone is terminated and initialized again when
//! another setting is asked for; displays are never terminated on drop.

use crate::env::ScreenEnv;
use crate::{Backend, MesaError, Screen};
use khronos_egl as egl;
use std::ffi::{c_char, c_void, CStr};
use std::sync::{Mutex, OnceLock};

type Instance = egl::DynamicInstance<egl::EGL1_4>;

const EGL_PLATFORM_SURFACELESS_MESA: egl::Enum = 0x31DD;
const EGL_PLATFORM_DEVICE_EXT: egl::Enum = 0x313F;
const EGL_CONTEXT_OPENGL_PROFILE_MASK: egl::Int = 0x30FD;
const EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT: egl::Int = 0x0000_0002;
const EGL_EXTENSIONS: egl::Int = 0x3055;

type GetPlatformDisplayExt =
    unsafe extern "system" fn(egl::Enum, *mut c_void, *const egl::Int) -> *mut c_void;
type QueryDevicesExt =
    unsafe extern "system" fn(egl::Int, *mut *mut c_void, *mut egl::Int) -> egl::Boolean;
type QueryDeviceStringExt = unsafe extern "system" fn(*mut c_void, egl::Int) -> *const c_char;

struct Lib {
    egl: Instance,
    get_platform_display: GetPlatformDisplayExt,
    query_devices: Option<QueryDevicesExt>,
    query_device_string: Option<QueryDeviceStringExt>,
}

static LIB: OnceLock<Result<Lib, MesaError>> = OnceLock::new();

fn lib() -> Result<&'static Lib, MesaError> {
    LIB.get_or_init(load_lib).as_ref().map_err(Clone::clone)
}

fn load_lib() -> Result<Lib, MesaError> {
    // SAFETY: libEGL.so.1 is the system's EGL library (glvnd), loaded once for the life of
    // the process (never unloaded); khronos-egl checks every symbol it binds.
    let egl = unsafe { Instance::load_required() }.map_err(|e| MesaError::Unavailable {
        what: "libEGL.so.1".into(),
        reason: e.to_string(),
    })?;
    let get_platform_display = egl
        .get_proc_address("eglGetPlatformDisplayEXT")
        .ok_or_else(|| MesaError::Unavailable {
            what: "eglGetPlatformDisplayEXT".into(),
            reason: "EGL_EXT_platform_base is missing".into(),
        })?;
    // SAFETY: eglGetProcAddress returned these EGL extension functions by their names;
    // the types are their prototypes from EGL/eglext.h.
    let (get_platform_display, query_devices, query_device_string) = unsafe {
        (
            std::mem::transmute::<extern "system" fn(), GetPlatformDisplayExt>(
                get_platform_display,
            ),
            egl.get_proc_address("eglQueryDevicesEXT")
                .map(|f| std::mem::transmute::<extern "system" fn(), QueryDevicesExt>(f)),
            egl.get_proc_address("eglQueryDeviceStringEXT")
                .map(|f| std::mem::transmute::<extern "system" fn(), QueryDeviceStringExt>(f)),
        )
    };
    Ok(Lib {
        egl,
        get_platform_display,
        query_devices,
        query_device_string,
    })
}

/// Which EGL platform a display slot uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Platform {
    Surfaceless,
    SoftwareDevice,
}

impl Platform {
    fn name(self) -> &'static str {
        match self {
            Platform::Surfaceless => "EGL_PLATFORM_SURFACELESS_MESA",
            Platform::SoftwareDevice => "EGL_PLATFORM_DEVICE_EXT (Mesa software device)",
        }
    }
}

struct Slot {
    platform: Platform,
    /// The display handle (the same pointer across terminate/initialize).
    display: Option<usize>,
    /// The screen settings the display was initialized with; `None`: not initialized.
    screen: Option<Screen>,
    /// Live contexts on this display.
    live: usize,
}

static SLOTS: Mutex<[Slot; 2]> = Mutex::new([
    Slot {
        platform: Platform::Surfaceless,
        display: None,
        screen: None,
        live: 0,
    },
    Slot {
        platform: Platform::SoftwareDevice,
        display: None,
        screen: None,
        live: 0,
    },
]);

fn egl_error(call: &'static str, error: egl::Error) -> MesaError {
    MesaError::Egl {
        call,
        error: format!("{error:?} ({error})"),
    }
}

/// Finds (once) the display handle of a slot's platform.
fn display_of(lib: &Lib, platform: Platform) -> Result<usize, String> {
    match platform {
        Platform::Surfaceless => {
            // SAFETY: EGL_DEFAULT_DISPLAY (NULL) is the native display the surfaceless
            // platform expects; the attribute list is NULL (none).
            let d = unsafe {
                (lib.get_platform_display)(
                    EGL_PLATFORM_SURFACELESS_MESA,
                    std::ptr::null_mut(),
                    std::ptr::null(),
                )
            };
            if d.is_null() {
                Err(format!(
                    "eglGetPlatformDisplayEXT: {:?}",
                    lib.egl.get_error()
                ))
            } else {
                Ok(d as usize)
            }
        }
        Platform::SoftwareDevice => {
            let (Some(query_devices), Some(query_string)) =
                (lib.query_devices, lib.query_device_string)
            else {
                return Err("EGL_EXT_device_enumeration is missing".into());
            };
            let mut devices = [std::ptr::null_mut::<c_void>(); 16];
            let mut count: egl::Int = 0;
            // SAFETY: the array holds 16 device handles and EGL writes at most 16.
            let ok = unsafe { query_devices(16, devices.as_mut_ptr(), &mut count) };
            if ok != egl::TRUE {
                return Err("eglQueryDevicesEXT failed".into());
            }
            let count = usize::try_from(count).unwrap_or(0).min(devices.len());
            for &device in &devices[..count] {
                // SAFETY: `device` came from eglQueryDevicesEXT; the result is NULL or a
                // NUL-terminated string owned by EGL.
                let extensions = unsafe {
                    let s = query_string(device, EGL_EXTENSIONS);
                    if s.is_null() {
                        continue;
                    }
                    CStr::from_ptr(s).to_string_lossy().into_owned()
                };
                if !extensions
                    .split(' ')
                    .any(|e| e == "EGL_MESA_device_software")
                {
                    continue;
                }
                // SAFETY: `device` is an EGLDeviceEXT, the native display of the device
                // platform; no attributes.
                let d = unsafe {
                    (lib.get_platform_display)(EGL_PLATFORM_DEVICE_EXT, device, std::ptr::null())
                };
                if !d.is_null() {
                    return Ok(d as usize);
                }
            }
            Err("no EGL device with EGL_MESA_device_software".into())
        }
    }
}

/// Reserves a display whose screen has the wanted settings (initializing one if
/// needed) and returns its slot index and handle.
fn acquire(want: Screen) -> Result<(usize, egl::Display), MesaError> {
    let lib = lib()?;
    let mut slots = SLOTS.lock().unwrap_or_else(|p| p.into_inner());
    let to_display = |raw: usize| {
        // SAFETY: `raw` is an EGLDisplay returned by eglGetPlatformDisplayEXT; display
        // handles stay valid for the life of the process.
        unsafe { egl::Display::from_ptr(raw as *mut c_void) }
    };
    if let Some(i) = slots.iter().position(|s| s.screen == Some(want)) {
        slots[i].live += 1;
        let raw = slots[i].display.unwrap_or(0);
        return Ok((i, to_display(raw)));
    }
    // Prefer a display never initialized, then one initialized with other settings
    // but without live contexts (it is terminated and initialized again).
    let mut order: Vec<usize> = (0..slots.len())
        .filter(|&i| slots[i].screen.is_none())
        .collect();
    order.extend((0..slots.len()).filter(|&i| slots[i].screen.is_some() && slots[i].live == 0));
    let mut failures = Vec::new();
    for i in order {
        let slot = &mut slots[i];
        let raw = match slot.display {
            Some(raw) => raw,
            None => match display_of(lib, slot.platform) {
                Ok(raw) => {
                    slot.display = Some(raw);
                    raw
                }
                Err(e) => {
                    failures.push(format!("{}: {e}", slot.platform.name()));
                    continue;
                }
            },
        };
        let display = to_display(raw);
        if slot.screen.take().is_some() {
            lib.egl
                .terminate(display)
                .map_err(|e| egl_error("eglTerminate", e))?;
        }
        let initialized = {
            let _env = ScreenEnv::set(want.driver, want.threads);
            lib.egl.initialize(display)
        };
        match initialized {
            Ok(_) => {
                slot.screen = Some(want);
                slot.live = 1;
                return Ok((i, display));
            }
            Err(e) => failures.push(format!("{}: eglInitialize: {e:?}", slot.platform.name())),
        }
    }
    if slots.iter().all(|s| s.screen.is_none()) {
        return Err(MesaError::Unavailable {
            what: "EGL display".into(),
            reason: failures.join("; "),
        });
    }
    let busy: Vec<String> = slots
        .iter()
        .filter_map(|s| {
            s.screen
                .map(|sc| format!("{} with {} ({} live)", s.platform.name(), sc, s.live))
        })
        .collect();
    Err(MesaError::DriverUnavailable {
        backend: Backend::Egl,
        wanted: want.driver,
        wanted_threads: want.threads,
        detail: format!(
            "every EGL display this crate can use holds live contexts with other settings \
             [{}]{}; drop those contexts first, or use Backend::OsMesa (one more screen, \
             fixed by the first OSMesa context of the process)",
            busy.join("; "),
            if failures.is_empty() {
                String::new()
            } else {
                format!(" (unusable: {})", failures.join("; "))
            }
        ),
    })
}

fn release_slot(index: usize) {
    let mut slots = SLOTS.lock().unwrap_or_else(|p| p.into_inner());
    if let Some(slot) = slots.get_mut(index) {
        slot.live = slot.live.saturating_sub(1);
    }
}

/// One EGL context with its pbuffer.
pub(crate) struct EglContext {
    lib: &'static Lib,
    slot: usize,
    display: egl::Display,
    context: egl::Context,
    surface: egl::Surface,
}

/// Creates a context (made current on this thread) and returns it with its GL lookup.
pub(crate) fn create(want: Screen, width: u32, height: u32) -> Result<EglContext, MesaError> {
    let (slot, display) = acquire(want)?;
    let lib = lib()?;
    match create_on(lib, display, width, height) {
        Ok((context, surface)) => Ok(EglContext {
            lib,
            slot,
            display,
            context,
            surface,
        }),
        Err(e) => {
            release_slot(slot);
            Err(e)
        }
    }
}

fn attrib(lib: &Lib, display: egl::Display, config: egl::Config, name: egl::Int) -> egl::Int {
    lib.egl
        .get_config_attrib(display, config, name)
        .unwrap_or(-1)
}

fn create_on(
    lib: &'static Lib,
    display: egl::Display,
    width: u32,
    height: u32,
) -> Result<(egl::Context, egl::Surface), MesaError> {
    let e = &lib.egl;
    e.bind_api(egl::OPENGL_API)
        .map_err(|err| egl_error("eglBindAPI", err))?;
    let wanted = [
        egl::RED_SIZE,
        8,
        egl::GREEN_SIZE,
        8,
        egl::BLUE_SIZE,
        8,
        egl::ALPHA_SIZE,
        8,
        egl::DEPTH_SIZE,
        24,
        egl::SURFACE_TYPE,
        egl::PBUFFER_BIT,
        egl::RENDERABLE_TYPE,
        egl::OPENGL_BIT,
        egl::NONE,
    ];
    let count = e
        .matching_config_count(display, &wanted)
        .map_err(|err| egl_error("eglChooseConfig", err))?;
    let mut configs = Vec::with_capacity(count.max(1));
    e.choose_config(display, &wanted, &mut configs)
        .map_err(|err| egl_error("eglChooseConfig", err))?;
    // eglChooseConfig treats sizes as minimums and also offers 16-bit channels, deeper
    // depth and multisampled configs: keep exactly RGBA8 + depth 24, single-sampled,
    // and prefer the one without stencil.
    let describe = |c: egl::Config| {
        let a = |n| attrib(lib, display, c, n);
        (
            [
                a(egl::RED_SIZE),
                a(egl::GREEN_SIZE),
                a(egl::BLUE_SIZE),
                a(egl::ALPHA_SIZE),
            ],
            a(egl::DEPTH_SIZE),
            a(egl::STENCIL_SIZE),
            a(egl::SAMPLES).max(a(egl::SAMPLE_BUFFERS)),
        )
    };
    let config = configs
        .iter()
        .copied()
        .filter(|&c| {
            let (rgba, depth, _, samples) = describe(c);
            rgba == [8, 8, 8, 8] && depth == 24 && samples == 0
        })
        .min_by_key(|&c| describe(c).2)
        .ok_or_else(|| MesaError::NoMatchingConfig {
            offered: configs
                .iter()
                .map(|&c| {
                    let (rgba, depth, stencil, samples) = describe(c);
                    format!(
                        "R{}G{}B{}A{} D{} S{} MS{}",
                        rgba[0], rgba[1], rgba[2], rgba[3], depth, stencil, samples
                    )
                })
                .collect::<Vec<_>>()
                .join(", "),
        })?;
    let max_w = attrib(lib, display, config, egl::MAX_PBUFFER_WIDTH);
    let max_h = attrib(lib, display, config, egl::MAX_PBUFFER_HEIGHT);
    let (w, h) = (egl::Int::try_from(width), egl::Int::try_from(height));
    let (Ok(w), Ok(h)) = (w, h) else {
        return Err(MesaError::InvalidSize {
            width,
            height,
            limit: "larger than EGLint".into(),
        });
    };
    if (max_w > 0 && w > max_w) || (max_h > 0 && h > max_h) {
        return Err(MesaError::InvalidSize {
            width,
            height,
            limit: format!("EGL_MAX_PBUFFER_WIDTH/HEIGHT are {max_w}x{max_h}"),
        });
    }
    let context = e
        .create_context(
            display,
            config,
            None,
            &[
                EGL_CONTEXT_OPENGL_PROFILE_MASK,
                EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                egl::NONE,
            ],
        )
        .map_err(|err| egl_error("eglCreateContext", err))?;
    let surface = match e.create_pbuffer_surface(
        display,
        config,
        &[egl::WIDTH, w, egl::HEIGHT, h, egl::NONE],
    ) {
        Ok(s) => s,
        Err(err) => {
            let _ = e.destroy_context(display, context);
            return Err(egl_error("eglCreatePbufferSurface", err));
        }
    };
    if let Err(err) = e.make_current(display, Some(surface), Some(surface), Some(context)) {
        let _ = e.destroy_surface(display, surface);
        let _ = e.destroy_context(display, context);
        return Err(egl_error("eglMakeCurrent", err));
    }
    Ok((context, surface))
}

impl EglContext {
    /// The GL entry point `name` (glvnd's dispatch stub; non-null even for unknown names).
    pub(crate) fn lookup(&self, name: &str) -> Option<*const c_void> {
        self.lib
            .egl
            .get_proc_address(name)
            .map(|f| f as *const c_void)
    }

    /// Makes this context current on this thread.
    ///
    /// Mesa's EGL and OSMesa share one GL dispatch (libglapi), and `eglMakeCurrent`
    /// does nothing when EGL believes the context is already current, so a context
    /// that EGL still lists as current (while OSMesa took the dispatch) is released
    /// first.
    pub(crate) fn make_current(&self) -> Result<(), MesaError> {
        let e = &self.lib.egl;
        if e.get_current_context() == Some(self.context) {
            e.make_current(self.display, None, None, None)
                .map_err(|err| egl_error("eglMakeCurrent(EGL_NO_CONTEXT)", err))?;
        }
        e.make_current(
            self.display,
            Some(self.surface),
            Some(self.surface),
            Some(self.context),
        )
        .map_err(|err| egl_error("eglMakeCurrent", err))
    }

    /// Releases and destroys the context; `current` says whether this crate made it
    /// current on this thread last. Returns whether the thread's binding was released.
    pub(crate) fn destroy(&mut self, current: bool) -> bool {
        let e = &self.lib.egl;
        let release = current || e.get_current_context() == Some(self.context);
        if release {
            let _ = e.make_current(self.display, None, None, None);
        }
        let _ = e.destroy_surface(self.display, self.surface);
        let _ = e.destroy_context(self.display, self.context);
        release_slot(self.slot);
        release
    }

    /// The EGL platform of this context's display.
    pub(crate) fn platform(&self) -> &'static str {
        let slots = SLOTS.lock().unwrap_or_else(|p| p.into_inner());
        slots.get(self.slot).map_or("?", |s| s.platform.name())
    }
}
