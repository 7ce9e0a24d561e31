//! A packaged system: an `.ssp` zip (SystemStructure.ssd at the root, the FMUs under
//! `resources/`, the .ssv files) of which the files the .ssd names are unpacked into a
//! temporary directory (within [`crate::unpack`]'s limits), or a folder with the same layout
//! used in place; and the writer that packages one. Either way a `source` resolves only
//! inside the package.

use std::fs::File;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use zip::write::SimpleFileOptions;

use super::error::{Result, SspError};
use super::ssd::System;
use crate::unpack::{relative_inside, UnpackError, Unpacker};

/// The .ssd's name inside a package (SSP 1.0).
pub const SSD_NAME: &str = "SystemStructure.ssd";

/// A file the .ssd names: where it is on disk, and the name messages give it
/// (`x.ssp/resources/sbs.fmu` for a file inside an archive).
pub struct PackageFile {
    pub path: PathBuf,
    pub shown: PathBuf,
}

/// Where a package's files come from. An archive's entries are unpacked only when the
/// .ssd names them, so an entry nothing uses costs nothing.
enum Files {
    Archive {
        archive: Mutex<Unpacker>,
        /// Removed when the package is dropped; holds only the unpacked entries.
        _unpacked: tempfile::TempDir,
        path: PathBuf,
    },
    Folder(PathBuf),
}

impl Files {
    /// The file `source` (an .ssd attribute, relative to the package root) names. A source
    /// that is absolute, has `..` or leads outside the package (through a link in a folder)
    /// is refused: a package reads only its own files.
    fn file(&self, source: &str) -> std::result::Result<PackageFile, String> {
        let inside = inside_package(source)?;
        match self {
            Files::Archive { archive, path, .. } => {
                let mut archive = archive.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
                let on_disk = archive.file(&inside).map_err(|error| match error {
                    UnpackError::Missing(_) => "is missing from the package".to_owned(),
                    other => format!("cannot be unpacked: {other}"),
                })?;
                Ok(PackageFile {
                    path: on_disk,
                    shown: path.join(&inside),
                })
            }
            Files::Folder(folder) => folder_file(folder, &inside),
        }
    }
}

/// `inside` (a checked relative path) in `folder`, which it must not leave through a link.
fn folder_file(folder: &Path, inside: &Path) -> std::result::Result<PackageFile, String> {
    let path = folder.join(inside);
    let real = path.canonicalize().map_err(|_| "is missing from the package".to_owned())?;
    let root = folder.canonicalize().map_err(|e| format!("{}: {e}", folder.display()))?;
    if !real.starts_with(&root) {
        return Err(format!("leads outside the package (to {})", real.display()));
    }
    Ok(PackageFile {
        shown: path.clone(),
        path,
    })
}

fn inside_package(source: &str) -> std::result::Result<PathBuf, String> {
    relative_inside(source)
        .ok_or_else(|| "is not a relative path inside the package (no absolute path, no '..')".to_owned())
}

/// The resolver [`System::read`] takes for a folder: files relative to `folder`.
pub fn in_folder(folder: &Path) -> impl Fn(&str) -> std::result::Result<PackageFile, String> + '_ {
    move |source| folder_file(folder, &inside_package(source)?)
}

/// An opened `.ssp`: its files and its parsed system.
pub struct SspPackage {
    files: Files,
    pub system: System,
}

impl SspPackage {
    /// Opens `path`: a folder (containing SystemStructure.ssd), an .ssd file, or a zip.
    pub fn open(path: &Path) -> Result<SspPackage> {
        let io_error = |source| SspError::Io {
            path: path.to_owned(),
            source,
        };
        let no_ssd = || SspError::Io {
            path: path.to_owned(),
            source: std::io::Error::new(std::io::ErrorKind::NotFound, format!("no {SSD_NAME} in it")),
        };
        let (files, ssd) = if path.is_dir() {
            (Files::Folder(path.to_owned()), path.join(SSD_NAME))
        } else if path.extension().is_some_and(|e| e == "ssd") {
            let folder = path.parent().unwrap_or(Path::new(".")).to_owned();
            (Files::Folder(folder), path.to_owned())
        } else {
            let file = File::open(path).map_err(io_error)?;
            let unpacked = tempfile::Builder::new().prefix("ssp-").tempdir().map_err(io_error)?;
            let archive_error = |source| SspError::Archive {
                path: path.to_owned(),
                source,
            };
            let mut archive = Unpacker::open(file, unpacked.path()).map_err(archive_error)?;
            if !archive.contains(Path::new(SSD_NAME)) {
                return Err(no_ssd());
            }
            let ssd = archive.file(Path::new(SSD_NAME)).map_err(archive_error)?;
            let files = Files::Archive {
                archive: Mutex::new(archive),
                _unpacked: unpacked,
                path: path.to_owned(),
            };
            (files, ssd)
        };
        if !ssd.is_file() {
            return Err(no_ssd());
        }
        // Messages name the files inside the archive (`x.ssp/SystemStructure.ssd:12`),
        // not the temporary folder.
        let shown = match &files {
            Files::Archive { path, .. } => path.join(SSD_NAME),
            Files::Folder(_) => ssd.clone(),
        };
        let system = System::read(&ssd, &shown, &|source| files.file(source))?;
        Ok(SspPackage { files, system })
    }

    /// The file a component's `source` names, checked to be inside the package; the error
    /// names the component and its line.
    pub fn component_fmu(&self, component: &str) -> Result<PathBuf> {
        let component = self.system.component(component).unwrap_or_else(|| {
            panic!("component_fmu: '{component}' is not a component of the system")
        });
        self.files
            .file(&component.source)
            .map(|file| file.path)
            .map_err(|message| SspError::At {
                location: component.location.clone(),
                message: format!("component '{}': FMU '{}' {message}", component.name, component.source),
            })
    }
}

/// One FMU to package: the component `source` it satisfies (as written in the .ssd, e.g.
/// `resources/controller.fmu`) and the file to store there. Any controller FMU can thus be
/// packaged under the name the .ssd expects.
pub struct PackagedFmu<'a> {
    pub source: &'a str,
    pub path: &'a Path,
}

/// Which SystemStructure.ssd a package carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SsdVariant {
    /// The source as written: for libcosim, ecos, fmpy and our masters.
    AsWritten,
    /// Generated from the source for OMSimulator ([`super::variant::for_omsimulator`]).
    OmSimulator,
}

/// Writes the `.ssp` zip `out`: `ssd` (or its `variant`) as SystemStructure.ssd, each FMU at
/// its `source`, each .ssv at the root under its file name. Checked first: the .ssd parses (its bindings read
/// from next to it), every component's source is among `fmus`, every FMU given is used, and
/// every bound .ssv is among `ssv_files` (under the name the binding uses).
pub fn write_ssp(
    out: &Path,
    ssd: &Path,
    variant: SsdVariant,
    fmus: &[PackagedFmu],
    ssv_files: &[&Path],
) -> Result<()> {
    let system = System::from_file(ssd)?;
    let at = |location: &super::error::Location, message: String| SspError::At {
        location: location.clone(),
        message,
    };
    let ssv_names: Vec<String> = ssv_files
        .iter()
        .map(|p| {
            p.file_name()
                .map(|n| n.to_string_lossy().into_owned())
                .unwrap_or_default()
        })
        .collect();
    for component in &system.components {
        if !fmus.iter().any(|f| f.source == component.source) {
            return Err(at(
                &component.location,
                format!(
                    "component '{}': no FMU given for its source '{}'",
                    component.name, component.source
                ),
            ));
        }
        for binding in &component.parameter_bindings {
            if let Some(source) = &binding.source {
                if !ssv_names.iter().any(|n| n == source) {
                    return Err(at(
                        &binding.location,
                        format!("parameter set '{source}' is bound but not among the .ssv files to package"),
                    ));
                }
            }
        }
    }
    for fmu in fmus {
        if !system.components.iter().any(|c| c.source == fmu.source) {
            return Err(SspError::at(
                ssd,
                1,
                format!(
                    "no component has source '{}' ({})",
                    fmu.source,
                    fmu.path.display()
                ),
            ));
        }
    }
    let io_error = |path: &Path| {
        let path = path.to_owned();
        move |source| SspError::Io { path, source }
    };
    let file = File::create(out).map_err(io_error(out))?;
    let mut zip = zip::ZipWriter::new(file);
    let ssd_text = std::fs::read_to_string(ssd).map_err(io_error(ssd))?;
    let ssd_text = match variant {
        SsdVariant::AsWritten => ssd_text,
        SsdVariant::OmSimulator => super::variant::for_omsimulator(&ssd_text)
            .map_err(|e| SspError::at(ssd, 1, format!("cannot write the OMSimulator variant: {e}")))?,
    };
    let mut add_bytes = |name: &str, bytes: &[u8]| -> Result<()> {
        let options =
            SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
        zip.start_file(name, options)
            .map_err(|source| SspError::Archive {
                path: out.to_owned(),
                source: source.into(),
            })?;
        zip.write_all(bytes).map_err(io_error(out))
    };
    add_bytes(SSD_NAME, ssd_text.as_bytes())?;
    let files = fmus.iter().map(|f| (f.source, f.path)).chain(ssv_names.iter().map(String::as_str).zip(ssv_files.iter().copied()));
    for (name, from) in files {
        let bytes = std::fs::read(from).map_err(io_error(from))?;
        add_bytes(name, &bytes)?;
    }
    zip.finish().map_err(|source| SspError::Archive {
        path: out.to_owned(),
        source: source.into(),
    })?;
    Ok(())
}
