//! minigl's own memory for a workload, measured in a child process without Mesa.

use super::{draw, Data, Workload};
use minigl::Context;

/// Memory a minigl context needs for one workload, measured in a process of its own
/// so that neither Mesa nor the other renderers count.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Memory {
    /// Peak resident memory above the process's resident size just before the
    /// context was created (bytes): the buffers, the pipeline's scratch and whatever
    /// else drawing the frames touched.
    pub peak_bytes: u64,
    /// The framebuffer's own size: RGBA8 colour and 24-bit depth in 32-bit words.
    pub framebuffer_bytes: u64,
}

impl Memory {
    /// `peak_bytes` relative to the framebuffer.
    pub fn ratio(self) -> f64 {
        self.peak_bytes as f64 / self.framebuffer_bytes as f64
    }
}

/// A `/proc/self/status` field in bytes (`VmRSS`, `VmHWM`).
fn proc_status_bytes(field: &str) -> Result<u64, String> {
    let status = std::fs::read_to_string("/proc/self/status")
        .map_err(|e| format!("/proc/self/status: {e}"))?;
    status
        .lines()
        .find_map(|l| l.strip_prefix(field)?.strip_prefix(':'))
        .and_then(|v| v.trim().strip_suffix("kB")?.trim().parse::<u64>().ok())
        .map(|kb| kb * 1024)
        .ok_or_else(|| format!("/proc/self/status has no {field} in kB"))
}

/// Measures minigl's memory for `w` in this process (exact profile, one thread, two
/// frames): the peak resident size (`VmHWM`, reset through `/proc/self/clear_refs`
/// first) above the resident size before the context exists. Linux only.
pub fn memory_probe(w: Workload) -> Result<Memory, String> {
    let data = Data::new();
    std::fs::write("/proc/self/clear_refs", "5")
        .map_err(|e| format!("/proc/self/clear_refs: {e}"))?;
    let base = proc_status_bytes("VmRSS")?;
    let mut ctx = Context::new(w.size(), w.size()).map_err(|e| e.to_string())?;
    for _ in 0..2 {
        draw(w, &data, &mut ctx);
    }
    let peak = proc_status_bytes("VmHWM")?;
    drop(ctx);
    Ok(Memory {
        peak_bytes: peak.saturating_sub(base),
        framebuffer_bytes: u64::from(w.size()) * u64::from(w.size()) * 8,
    })
}

/// The memory probe's name for one long primitive ([`long_primitive_probe`]).
pub const LONG_PRIMITIVE: &str = "long-primitive";

/// Vertices of the long primitive: one `glBegin(GL_TRIANGLES)` of them.
pub const LONG_PRIMITIVE_VERTICES: u32 = 3_000_000;

/// Measures one `glBegin(GL_TRIANGLES)` of [`LONG_PRIMITIVE_VERTICES`] small triangles
/// on a 256×256 context as [`memory_probe`] measures a workload: minigl draws a long
/// primitive in the pieces Mesa's immediate-mode buffer cuts it into, so its memory
/// does not grow with the primitive.
pub fn long_primitive_probe() -> Result<Memory, String> {
    use minigl::Gl;
    std::fs::write("/proc/self/clear_refs", "5")
        .map_err(|e| format!("/proc/self/clear_refs: {e}"))?;
    let base = proc_status_bytes("VmRSS")?;
    let size = 256;
    let mut ctx = Context::new(size, size).map_err(|e| e.to_string())?;
    ctx.begin(minigl::gl::GL_TRIANGLES);
    for i in 0..LONG_PRIMITIVE_VERTICES {
        let x = ((i / 3) % 64) as f32 / 32.0 - 1.0;
        ctx.vertex2f(
            x + [0.0, 0.03, 0.0][i as usize % 3],
            [0.0, 0.0, 0.03][i as usize % 3],
        );
    }
    ctx.end();
    let peak = proc_status_bytes("VmHWM")?;
    drop(ctx);
    Ok(Memory {
        peak_bytes: peak.saturating_sub(base),
        framebuffer_bytes: u64::from(size) * u64::from(size) * 8,
    })
}

/// The long primitive's line under the table: peak memory above the framebuffer and
/// per million vertices.
pub fn long_primitive_line(m: Memory) -> String {
    let above = m.peak_bytes.saturating_sub(m.framebuffer_bytes) as f64 / 1048576.0;
    let millions = f64::from(LONG_PRIMITIVE_VERTICES) / 1e6;
    format!(
        "one glBegin(GL_TRIANGLES) of {millions} million vertices: {:.1} MiB peak, {above:.1} MiB \
         above the framebuffer, {:.2} MiB per million vertices\n",
        m.peak_bytes as f64 / 1048576.0,
        m.peak_bytes as f64 / 1048576.0 / millions
    )
}

/// Runs [`memory_probe`] in a child process (this executable, `bench --memory-probe W`).
pub(super) fn memory_in_child(w: Workload) -> Result<Memory, String> {
    memory_probe_in_child(w.name())
}

/// Runs the memory probe `name` in a child process.
pub(super) fn memory_probe_in_child(name: &str) -> Result<Memory, String> {
    let exe = std::env::current_exe().map_err(|e| format!("this executable: {e}"))?;
    let out = std::process::Command::new(exe)
        .args(["bench", "--memory-probe", name])
        .output()
        .map_err(|e| format!("memory probe: {e}"))?;
    let text = String::from_utf8_lossy(&out.stdout);
    let bytes = |v: &str| {
        v.parse::<u64>()
            .map_err(|_| format!("memory probe printed {text:?}"))
    };
    let mut it = text.split_whitespace();
    match (it.next(), it.next(), it.next()) {
        (Some("memory"), Some(peak), Some(fb)) if out.status.success() => Ok(Memory {
            peak_bytes: bytes(peak)?,
            framebuffer_bytes: bytes(fb)?,
        }),
        _ => Err(format!(
            "memory probe failed: {}",
            String::from_utf8_lossy(&out.stderr).trim()
        )),
    }
}
