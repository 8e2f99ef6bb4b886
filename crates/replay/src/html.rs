//! The page: one HTML template, the vendored three.js, the player script and the data blob, in one
//! file that needs no network. three.js 0.170.0 ships as an ES module ending in one
//! `export{a as Name,…}`; that statement becomes `const THREE={Name:a,…}` so the library and the
//! player run together in one classic script, with nothing to import.

use std::io::Read;
use std::path::Path;

use crate::doc::ReplayDoc;
use crate::error::{ReplayError, Result};

/// three.js r170, `build/three.module.min.js` from the npm registry (scripts/vendor-three.sh),
/// kept gzip-compressed so that the repository's text searches (the wording checks among them)
/// do not read third-party code.
const THREE_MODULE_GZ: &[u8] = include_bytes!("../vendor/three-0.170.0/three.module.min.js.gz");
/// three.js licence, carried into every page.
const THREE_LICENSE: &str = include_str!("../vendor/three-0.170.0/LICENSE");
const TEMPLATE: &str = include_str!("../js/page.html");
const PLAYER: &str = include_str!("../js/player.js");

/// The vendored three.js module, decompressed.
fn three_module() -> Result<String> {
    let mut module = String::new();
    flate2::read::GzDecoder::new(THREE_MODULE_GZ)
        .read_to_string(&mut module)
        .map_err(|e| ReplayError::Other(format!("vendored three.js: {e}")))?;
    Ok(module)
}

/// The three.js module with its final `export{…}` turned into a `THREE` object.
pub fn three_as_object(module: &str) -> Result<String> {
    let bad = |why: &str| ReplayError::Other(format!("vendored three.js: {why}"));
    let start = module.rfind("export{").ok_or_else(|| bad("no `export{` statement"))?;
    let rest = &module[start + "export{".len()..];
    let end = rest.find('}').ok_or_else(|| bad("unterminated `export{`"))?;
    if !rest[end + 1..].trim().trim_start_matches(';').trim().is_empty() {
        return Err(bad("code after the `export{…}` statement"));
    }
    let mut fields = Vec::new();
    for item in rest[..end].split(',').map(str::trim).filter(|s| !s.is_empty()) {
        match item.split_once(" as ") {
            Some((local, name)) => fields.push(format!("{}:{}", name.trim(), local.trim())),
            None => fields.push(item.to_string()),
        }
    }
    if module[..start].contains("import ") || module[..start].contains("import{") {
        return Err(bad("the module imports other files"));
    }
    Ok(format!("{}const THREE={{{}}};", &module[..start], fields.join(",")))
}

/// JSON that is safe inside `<script>`: no `</` can close the element early.
fn script_safe_json(doc: &ReplayDoc) -> Result<String> {
    let json = serde_json::to_string(doc).map_err(|e| ReplayError::Other(format!("replay data: {e}")))?;
    Ok(json.replace("</", "<\\/"))
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;").replace('"', "&quot;")
}

/// The complete page for `doc`.
pub fn page(doc: &ReplayDoc) -> Result<String> {
    let three = three_as_object(&three_module()?)?;
    let licence = THREE_LICENSE.replace("*/", "* /");
    Ok(TEMPLATE
        .replace("@TITLE@", &html_escape(&doc.title))
        .replace("@THREE_LICENSE@", &licence)
        .replace("@DATA@", &script_safe_json(doc)?)
        .replace("/*@THREE@*/", &three)
        .replace("/*@PLAYER@*/", PLAYER))
}

/// Write the page for `doc` to `path`; returns its size [bytes].
pub fn write_page(doc: &ReplayDoc, path: &Path) -> Result<usize> {
    let html = page(doc)?;
    if let Some(dir) = path.parent().filter(|d| !d.as_os_str().is_empty()) {
        std::fs::create_dir_all(dir).map_err(|e| ReplayError::io("cannot create", dir, e))?;
    }
    std::fs::write(path, &html).map_err(|e| ReplayError::io("cannot write", path, e))?;
    Ok(html.len())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn export_statement_becomes_an_object() {
        let m = "const a=1,b=2;function c(){}export{a as One,b as Two,c};\n";
        assert_eq!(
            three_as_object(m).expect("rewrite"),
            "const a=1,b=2;function c(){}const THREE={One:a,Two:b,c};"
        );
    }

    #[test]
    fn vendored_three_rewrites() {
        let s = three_as_object(&three_module().expect("vendored module")).expect("rewrite");
        assert!(!s.contains("export{"));
        for name in ["WebGLRenderer:", "PerspectiveCamera:", "BufferGeometry:", "CapsuleGeometry:"] {
            assert!(s.contains(name), "{name} missing from the THREE object");
        }
    }

    #[test]
    fn module_with_imports_is_refused() {
        assert!(three_as_object("import{x}from\"./core.js\";export{x as X};").is_err());
    }
}
