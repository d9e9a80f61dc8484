//! Output files, checked before any work: the image format is decided from the file
//! name and the folder is proven writable up front, and the file is written whole or
//! not at all (a temporary file in the same folder, renamed into place).

use image::RgbaImage;
use std::io::Write as _;
use std::path::{Path, PathBuf};

/// The image formats `-o` accepts.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ImageFormat {
    /// `.png`: RGBA, 8 bits a channel.
    Png,
    /// `.ppm`: binary PPM (P6), RGB, 8 bits a channel (alpha dropped).
    Ppm,
}

impl ImageFormat {
    /// The format named by `path`'s extension (case-insensitive).
    pub fn from_path(path: &Path) -> Result<ImageFormat, String> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("png") => Ok(ImageFormat::Png),
            Some("ppm") => Ok(ImageFormat::Ppm),
            Some(other) => Err(format!(
                "{}: cannot write `.{other}` images; name the file .png (RGBA) or .ppm (RGB)",
                path.display()
            )),
            None => Err(format!(
                "{}: no file extension to choose the image format by; name the file .png (RGBA) or .ppm (RGB)",
                path.display()
            )),
        }
    }

    /// The encoded bytes of `image`.
    pub fn encode(self, image: &RgbaImage) -> Result<Vec<u8>, String> {
        match self {
            ImageFormat::Png => {
                let mut bytes = Vec::new();
                image
                    .write_to(
                        &mut std::io::Cursor::new(&mut bytes),
                        image::ImageFormat::Png,
                    )
                    .map_err(|e| e.to_string())?;
                Ok(bytes)
            }
            ImageFormat::Ppm => {
                let mut bytes =
                    format!("P6\n{} {}\n255\n", image.width(), image.height()).into_bytes();
                bytes.reserve(image.as_raw().len() / 4 * 3);
                for px in image.as_raw().chunks_exact(4) {
                    bytes.extend_from_slice(&px[..3]);
                }
                Ok(bytes)
            }
        }
    }
}

/// Fails unless files can be created in `dir` (which must exist): a probe file is
/// created there and removed again.
pub fn check_writable_dir(dir: &Path) -> Result<(), String> {
    let probe = dir.join(format!(".minigl-write-probe-{}", std::process::id()));
    let shown = if dir.as_os_str().is_empty() {
        Path::new(".")
    } else {
        dir
    };
    std::fs::File::create(&probe)
        .map_err(|e| format!("{}: cannot write here: {e}", shown.display()))?;
    let _ = std::fs::remove_file(&probe);
    Ok(())
}

/// A file that will be written at the end of a command: its folder was checked first.
#[derive(Clone, Debug)]
pub struct OutputFile {
    path: PathBuf,
}

impl OutputFile {
    /// Checks that `path` can be written (its folder exists and takes new files; the
    /// path is not a folder) before any work is done.
    pub fn prepare(path: &Path) -> Result<OutputFile, String> {
        if path.is_dir() {
            return Err(format!("{}: is a folder, not a file", path.display()));
        }
        let dir = path.parent().unwrap_or(Path::new(""));
        let dir_shown = if dir.as_os_str().is_empty() {
            Path::new(".")
        } else {
            dir
        };
        if !dir_shown.is_dir() {
            return Err(format!(
                "{}: the folder {} does not exist",
                path.display(),
                dir_shown.display()
            ));
        }
        check_writable_dir(dir_shown).map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(OutputFile {
            path: path.to_path_buf(),
        })
    }

    /// The path.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Writes `bytes` whole: into a temporary file beside the target, then renamed.
    pub fn write(&self, bytes: &[u8]) -> Result<(), String> {
        let dir = self.path.parent().unwrap_or(Path::new(""));
        let name = self
            .path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let tmp = dir.join(format!(".{name}.minigl-{}.tmp", std::process::id()));
        let result = std::fs::File::create(&tmp)
            .and_then(|mut f| f.write_all(bytes).and_then(|()| f.sync_all()))
            .and_then(|()| std::fs::rename(&tmp, &self.path));
        if let Err(e) = result {
            let _ = std::fs::remove_file(&tmp);
            return Err(format!("{}: {e}", self.path.display()));
        }
        Ok(())
    }
}

/// An image file: its format decided and its folder checked before any work.
#[derive(Clone, Debug)]
pub struct ImageOutput {
    file: OutputFile,
    format: ImageFormat,
}

impl ImageOutput {
    /// Decides the format from `path` and checks that it can be written.
    pub fn prepare(path: &Path) -> Result<ImageOutput, String> {
        let format = ImageFormat::from_path(path)?;
        Ok(ImageOutput {
            file: OutputFile::prepare(path)?,
            format,
        })
    }

    /// The path.
    pub fn path(&self) -> &Path {
        self.file.path()
    }

    /// Encodes and writes `image`.
    pub fn write(&self, image: &RgbaImage) -> Result<(), String> {
        let bytes = self
            .format
            .encode(image)
            .map_err(|e| format!("{}: {e}", self.path().display()))?;
        self.file.write(&bytes)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn scratch(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("minigl-output-{}-{name}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn formats_by_extension_and_clear_errors_otherwise() {
        assert_eq!(
            ImageFormat::from_path(Path::new("a.PNG")),
            Ok(ImageFormat::Png)
        );
        assert_eq!(
            ImageFormat::from_path(Path::new("a.ppm")),
            Ok(ImageFormat::Ppm)
        );
        let e = ImageFormat::from_path(Path::new("a.jpg")).unwrap_err();
        assert!(e.contains("`.jpg`") && e.contains(".png"), "{e}");
        let e = ImageFormat::from_path(Path::new("out")).unwrap_err();
        assert!(e.contains("no file extension"), "{e}");
    }

    #[test]
    fn ppm_is_p6_rgb() {
        let img = RgbaImage::from_raw(2, 1, vec![1, 2, 3, 4, 5, 6, 7, 8]).unwrap();
        let b = ImageFormat::Ppm.encode(&img).unwrap();
        assert_eq!(b, b"P6\n2 1\n255\n\x01\x02\x03\x05\x06\x07");
    }

    #[test]
    fn missing_folder_and_folder_targets_fail_before_work() {
        let d = scratch("prep");
        let e = OutputFile::prepare(&d.join("no/such/x.png")).unwrap_err();
        assert!(e.contains("does not exist"), "{e}");
        let e = OutputFile::prepare(&d).unwrap_err();
        assert!(e.contains("is a folder"), "{e}");
        let f = ImageOutput::prepare(&d.join("x.png")).unwrap();
        assert!(!f.path().exists(), "preparing writes nothing");
        f.write(&RgbaImage::new(1, 1)).unwrap();
        assert!(f.path().exists());
        let leftovers: Vec<_> = std::fs::read_dir(&d)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        assert_eq!(leftovers.len(), 1, "{leftovers:?}");
    }
}
