//! Reading URDF without ROS: urdf-rs resolves `package://` paths by asking ROS and panics without
//! it, so mesh filenames are rewritten here first, from a map of package folders or relative to
//! the URDF's own folder, and urdf-rs only ever sees the rewritten text.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use crate::error::RobotError;
use crate::model::RobotModel;

/// Folders of the ROS packages a URDF names, by package name.
#[derive(Clone, Debug, Default)]
pub struct PackageMap {
    /// Package name to folder.
    pub folders: BTreeMap<String, PathBuf>,
}

impl PackageMap {
    /// A map with one package.
    pub fn with(mut self, package: &str, folder: impl Into<PathBuf>) -> PackageMap {
        self.folders.insert(package.to_string(), folder.into());
        self
    }

    /// The file a URDF filename names: `package://P/rest` under P's folder, a relative path under
    /// `base`, an absolute path or `file://` path as it is.
    pub fn resolve(&self, filename: &str, base: &Path) -> Result<PathBuf, RobotError> {
        if let Some(rest) = filename.strip_prefix("package://") {
            let (package, path) = rest.split_once('/').unwrap_or((rest, ""));
            let folder = self.folders.get(package).ok_or_else(|| RobotError::UnknownPackage {
                package: package.to_string(),
                filename: filename.to_string(),
            })?;
            return Ok(folder.join(path));
        }
        let path = Path::new(filename.strip_prefix("file://").unwrap_or(filename));
        Ok(if path.is_absolute() { path.to_path_buf() } else { base.join(path) })
    }
}

/// Rewrites every `filename="…"` attribute of the XML to the file it resolves to.
fn resolve_filenames(xml: &str, base: &Path, packages: &PackageMap) -> Result<String, RobotError> {
    const ATTRIBUTE: &str = "filename=\"";
    let mut out = String::with_capacity(xml.len());
    let mut rest = xml;
    while let Some(start) = rest.find(ATTRIBUTE) {
        let value_start = start + ATTRIBUTE.len();
        let Some(length) = rest[value_start..].find('"') else { break };
        let filename = &rest[value_start..value_start + length];
        out.push_str(&rest[..value_start]);
        out.push_str(&packages.resolve(filename, base)?.to_string_lossy());
        rest = &rest[value_start + length..];
    }
    out.push_str(rest);
    Ok(out)
}

/// Parses URDF text whose relative filenames are relative to `base`.
pub fn parse_urdf(xml: &str, base: &Path, packages: &PackageMap) -> Result<RobotModel, RobotError> {
    let resolved = resolve_filenames(xml, base, packages)?;
    let robot = urdf_rs::read_from_string(&resolved).map_err(|e| RobotError::Parse(e.to_string()))?;
    RobotModel::from_urdf(&robot)
}

/// Reads and parses a URDF file.
pub fn load_urdf(path: &Path, packages: &PackageMap) -> Result<RobotModel, RobotError> {
    let xml = std::fs::read_to_string(path)
        .map_err(|source| RobotError::Read { path: path.to_path_buf(), source })?;
    parse_urdf(&xml, path.parent().unwrap_or(Path::new(".")), packages)
}
