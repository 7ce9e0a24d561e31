//! Bounded unpacking of the zip archives the tools read (`.ssp`, `.fmu`): a hostile or broken
//! archive can neither fill the disk (a cap on the entry count and on the bytes unpacked,
//! enforced on the bytes actually written, not on the sizes the archive declares), nor
//! write or point outside the folder (entry names are plain relative paths, symbolic links
//! are refused), and only the entries asked for are unpacked.

use std::collections::HashMap;
use std::fs::File;
use std::io::{self, Read};
use std::path::{Component, Path, PathBuf};

/// More entries than any FMU or system package of ours has by two orders of magnitude.
pub const MAX_ENTRIES: usize = 10_000;
/// Bytes one archive may unpack to: our largest FMU unpacks to a few MiB.
pub const MAX_UNPACKED_BYTES: u64 = 256 << 20;

#[derive(Debug, thiserror::Error)]
pub enum UnpackError {
    #[error("not a readable zip archive: {0}")]
    Zip(#[from] zip::result::ZipError),

    #[error("{0} entries, more than the {MAX_ENTRIES} allowed")]
    TooManyEntries(usize),

    #[error("entry '{0}' is a symbolic link; links are not unpacked")]
    Symlink(String),

    #[error("entry '{0}' is not a plain relative path inside the archive")]
    Escapes(String),

    #[error("entry '{0}' would take the unpacked size past the limit of {limit} MiB", limit = MAX_UNPACKED_BYTES >> 20)]
    TooLarge(String),

    #[error("no entry '{0}'")]
    Missing(String),

    #[error("unpacking entry '{name}': {error}")]
    Io { name: String, error: io::Error },
}

/// `name` as a relative path of plain components (`.` dropped), or None if it is empty,
/// absolute, or has a `..`, a drive prefix or a NUL byte: the only names that stay inside
/// the folder whatever the links in it.
pub fn relative_inside(name: &str) -> Option<PathBuf> {
    if name.contains('\0') || name.contains('\\') {
        return None;
    }
    let mut inside = PathBuf::new();
    for component in Path::new(name).components() {
        match component {
            Component::Normal(part) => inside.push(part),
            Component::CurDir => {}
            Component::ParentDir | Component::RootDir | Component::Prefix(_) => return None,
        }
    }
    (!inside.as_os_str().is_empty()).then_some(inside)
}

/// An archive opened for unpacking into `root`. Every entry was checked at opening: a
/// plain relative name, no symbolic link, not too many.
pub struct Unpacker {
    archive: zip::ZipArchive<File>,
    root: PathBuf,
    /// Entry index of each file (not directory) by its relative path.
    files: HashMap<PathBuf, usize>,
    unpacked_bytes: u64,
}

impl Unpacker {
    pub fn open(archive: File, root: &Path) -> Result<Unpacker, UnpackError> {
        let mut archive = zip::ZipArchive::new(archive)?;
        if archive.len() > MAX_ENTRIES {
            return Err(UnpackError::TooManyEntries(archive.len()));
        }
        let mut files = HashMap::new();
        for index in 0..archive.len() {
            let entry = archive.by_index_raw(index)?;
            let name = entry.name().to_owned();
            if entry.is_symlink() {
                return Err(UnpackError::Symlink(name));
            }
            let path = relative_inside(&name).ok_or_else(|| UnpackError::Escapes(name.clone()))?;
            if !entry.is_dir() {
                files.insert(path, index);
            }
        }
        Ok(Unpacker {
            archive,
            root: root.to_owned(),
            files,
            unpacked_bytes: 0,
        })
    }

    /// Whether the archive has a file at `path` (relative, as from [`relative_inside`]).
    pub fn contains(&self, path: &Path) -> bool {
        self.files.contains_key(path)
    }

    /// Unpacks the file at `path` (relative, as from [`relative_inside`]) under the root,
    /// once; returns where it is.
    pub fn file(&mut self, path: &Path) -> Result<PathBuf, UnpackError> {
        let target = self.root.join(path);
        if target.is_file() {
            return Ok(target);
        }
        let index = *self
            .files
            .get(path)
            .ok_or_else(|| UnpackError::Missing(path.display().to_string()))?;
        let mut entry = self.archive.by_index(index)?;
        let name = entry.name().to_owned();
        let io_error = |error| UnpackError::Io {
            name: name.clone(),
            error,
        };
        let left = MAX_UNPACKED_BYTES - self.unpacked_bytes;
        if entry.size() > left {
            return Err(UnpackError::TooLarge(name));
        }
        if let Some(parent) = target.parent() {
            std::fs::create_dir_all(parent).map_err(io_error)?;
        }
        let mut out = File::create(&target).map_err(io_error)?;
        // The declared size may lie: the bytes written are what counts.
        let written = io::copy(&mut (&mut entry).take(left + 1), &mut out).map_err(io_error)?;
        if written > left {
            drop(out);
            let _ = std::fs::remove_file(&target);
            return Err(UnpackError::TooLarge(name));
        }
        self.unpacked_bytes += written;
        if let Some(mode) = entry.unix_mode() {
            use std::os::unix::fs::PermissionsExt;
            let permissions = std::fs::Permissions::from_mode(mode & 0o755);
            std::fs::set_permissions(&target, permissions).map_err(io_error)?;
        }
        Ok(target)
    }

    /// Unpacks every file (an FMU needs them all: binaries, resources).
    pub fn all(&mut self) -> Result<(), UnpackError> {
        let mut paths: Vec<PathBuf> = self.files.keys().cloned().collect();
        paths.sort_by_key(|p| self.files[p]);
        for path in paths {
            self.file(&path)?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn only_plain_relative_names_are_inside() {
        assert_eq!(relative_inside("resources/./a.fmu"), Some(PathBuf::from("resources/a.fmu")));
        for outside in ["/etc/passwd", "../x.fmu", "resources/../../x", "", ".", "a\\..\\b", "a\0b"] {
            assert_eq!(relative_inside(outside), None, "{outside:?}");
        }
    }

    fn zip_with(path: &Path, build: impl FnOnce(&mut zip::ZipWriter<File>)) {
        let mut zip = zip::ZipWriter::new(File::create(path).unwrap());
        build(&mut zip);
        zip.finish().unwrap();
    }

    #[test]
    fn only_the_requested_entry_is_unpacked() {
        let dir = tempfile::tempdir().unwrap();
        let archive = dir.path().join("a.zip");
        zip_with(&archive, |zip| {
            for name in ["x/wanted.txt", "other.txt"] {
                zip.start_file(name, zip::write::SimpleFileOptions::default()).unwrap();
                zip.write_all(name.as_bytes()).unwrap();
            }
        });
        let root = dir.path().join("out");
        let mut unpacker = Unpacker::open(File::open(&archive).unwrap(), &root).unwrap();
        let wanted = unpacker.file(Path::new("x/wanted.txt")).unwrap();
        assert_eq!(std::fs::read_to_string(wanted).unwrap(), "x/wanted.txt");
        assert!(!root.join("other.txt").exists());
        assert!(matches!(unpacker.file(Path::new("nope")), Err(UnpackError::Missing(_))));
    }

    #[test]
    fn an_entry_bigger_than_the_limit_is_refused_and_not_left_behind() {
        let dir = tempfile::tempdir().unwrap();
        let archive = dir.path().join("bomb.zip");
        let options = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated)
            .large_file(true);
        let zeros = vec![0u8; 1 << 20];
        zip_with(&archive, |zip| {
            zip.start_file("zeros.bin", options).unwrap();
            for _ in 0..(MAX_UNPACKED_BYTES >> 20) + 1 {
                zip.write_all(&zeros).unwrap();
            }
        });
        assert!(std::fs::metadata(&archive).unwrap().len() < MAX_UNPACKED_BYTES / 100);
        let root = dir.path().join("out");
        let mut unpacker = Unpacker::open(File::open(&archive).unwrap(), &root).unwrap();
        let error = unpacker.file(Path::new("zeros.bin")).err().unwrap();
        assert!(matches!(error, UnpackError::TooLarge(_)), "{error}");
        assert!(!root.join("zeros.bin").exists());
    }

    #[test]
    fn symbolic_links_and_escaping_names_are_refused_at_opening() {
        let dir = tempfile::tempdir().unwrap();
        let link = dir.path().join("link.zip");
        zip_with(&link, |zip| {
            zip.add_symlink("resources/a.fmu", "/etc/passwd", zip::write::SimpleFileOptions::default())
                .unwrap();
        });
        let error = Unpacker::open(File::open(&link).unwrap(), dir.path()).err().unwrap();
        assert_eq!(error.to_string(), "entry 'resources/a.fmu' is a symbolic link; links are not unpacked");
        let slip = dir.path().join("slip.zip");
        zip_with(&slip, |zip| {
            zip.start_file("../escaped.txt", zip::write::SimpleFileOptions::default()).unwrap();
        });
        let error = Unpacker::open(File::open(&slip).unwrap(), dir.path()).err().unwrap();
        assert!(matches!(error, UnpackError::Escapes(_)), "{error}");
    }
}
