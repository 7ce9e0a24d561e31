//! Where an FMU's files are: a `.fmu` zip unpacked into a temporary directory (removed when
//! dropped), or a folder that is already unpacked and is used as it is.

use std::path::{Path, PathBuf};

use super::error::{FmiError, Result};

pub enum FmuDirectory {
    Unpacked(tempfile::TempDir),
    Existing(PathBuf),
}

impl FmuDirectory {
    /// A folder is used in place; anything else is read as a zip archive and unpacked.
    pub fn open(fmu: &Path) -> Result<FmuDirectory> {
        let io_error = |source| FmiError::Io {
            path: fmu.to_owned(),
            source,
        };
        if fmu.is_dir() {
            // Absolute, so that the resource URI is absolute too.
            return Ok(FmuDirectory::Existing(
                fmu.canonicalize().map_err(io_error)?,
            ));
        }
        let file = std::fs::File::open(fmu).map_err(io_error)?;
        let directory = tempfile::Builder::new()
            .prefix("fmu-")
            .tempdir()
            .map_err(io_error)?;
        let archive_error = |source| FmiError::Archive {
            path: fmu.to_owned(),
            source,
        };
        crate::unpack::Unpacker::open(file, directory.path())
            .and_then(|mut archive| archive.all())
            .map_err(archive_error)?;
        Ok(FmuDirectory::Unpacked(directory))
    }

    pub fn path(&self) -> &Path {
        match self {
            FmuDirectory::Unpacked(directory) => directory.path(),
            FmuDirectory::Existing(path) => path,
        }
    }

    /// The `fmuResourceLocation` given to fmi2Instantiate.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.path().join("resources"))
    }
}

/// `file:///` URI of an absolute path, percent-encoding every byte outside RFC 3986's
/// unreserved set and `/` (spaces become `%20`), as Python's `Path.as_uri()` does for fmpy.
pub fn file_uri(path: &Path) -> String {
    use std::os::unix::ffi::OsStrExt;
    let mut uri = String::from("file://");
    for &byte in path.as_os_str().as_bytes() {
        if byte.is_ascii_alphanumeric() || b"-._~/".contains(&byte) {
            uri.push(char::from(byte));
        } else {
            uri.push_str(&format!("%{byte:02X}"));
        }
    }
    uri
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::io::Write;

    #[test]
    fn uri_percent_encodes_spaces_and_non_ascii() {
        assert_eq!(
            file_uri(Path::new("/tmp/my fmus/moc 1/resources")),
            "file:///tmp/my%20fmus/moc%201/resources"
        );
        assert_eq!(
            file_uri(Path::new("/data/Ballast_Tank-2~/ä#%")),
            "file:///data/Ballast_Tank-2~/%C3%A4%23%25"
        );
    }

    fn write_zip(path: &Path, entries: &[(&str, &str)]) {
        let mut zip = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
        for (name, content) in entries {
            zip.start_file(*name, zip::write::SimpleFileOptions::default())
                .unwrap();
            zip.write_all(content.as_bytes()).unwrap();
        }
        zip.finish().unwrap();
    }

    #[test]
    fn a_zip_is_unpacked_into_a_temporary_directory_removed_on_drop() {
        let scratch = tempfile::tempdir().unwrap();
        let fmu = scratch.path().join("model with space.fmu");
        write_zip(
            &fmu,
            &[
                ("modelDescription.xml", "<fmiModelDescription/>"),
                ("resources/table.csv", "1,2\n"),
            ],
        );
        let directory = FmuDirectory::open(&fmu).unwrap();
        let root = directory.path().to_owned();
        assert_eq!(
            std::fs::read_to_string(root.join("resources/table.csv")).unwrap(),
            "1,2\n"
        );
        assert_eq!(directory.resource_uri(), file_uri(&root.join("resources")));
        drop(directory);
        assert!(!root.exists());
    }

    #[test]
    fn an_unpacked_folder_is_used_in_place_and_kept() {
        let scratch = tempfile::tempdir().unwrap();
        let folder = scratch.path().join("unpacked");
        std::fs::create_dir(&folder).unwrap();
        let directory = FmuDirectory::open(&folder).unwrap();
        assert_eq!(directory.path(), folder.canonicalize().unwrap());
        drop(directory);
        assert!(folder.exists());
    }

    #[test]
    fn a_file_that_is_not_a_zip_is_an_error_naming_it() {
        let scratch = tempfile::tempdir().unwrap();
        let bogus = scratch.path().join("bogus.fmu");
        std::fs::write(&bogus, "not a zip").unwrap();
        let error = FmuDirectory::open(&bogus).err().unwrap().to_string();
        assert!(error.contains("bogus.fmu"), "{error}");
        assert!(error.contains("not a readable zip archive"), "{error}");
    }

    #[test]
    fn entries_escaping_the_directory_are_refused() {
        let scratch = tempfile::tempdir().unwrap();
        let evil = scratch.path().join("evil.fmu");
        write_zip(&evil, &[("../../escaped.txt", "x")]);
        assert!(FmuDirectory::open(&evil).is_err());
        assert!(!scratch.path().join("escaped.txt").exists());
    }
}
