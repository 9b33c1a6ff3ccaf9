//! The 3-D viewer's page: one self-contained HTML file holding the plan (as JSON) and the
//! viewer's bundle, so that it opens from `file://` with nothing beside it. A binary built
//! without the bundle (`cargo build` before `make viewer`) writes a page that says so.

use atamp_tamp::viewer::ViewerPlan;

/// The viewer's bundle, as `build.rs` found it: empty when it was not built.
const BUNDLE: &str = include_str!(concat!(env!("OUT_DIR"), "/viewer.js"));

/// Whether this binary carries the viewer's bundle.
pub fn has_bundle() -> bool {
    !BUNDLE.is_empty()
}

/// The page that plays `plan`.
pub fn page(plan: &ViewerPlan) -> Result<String, serde_json::Error> {
    page_with(plan, BUNDLE)
}

/// The page that plays `plan` with the viewer's `bundle`; an empty one gives the page that says
/// it is missing.
fn page_with(plan: &ViewerPlan, bundle: &str) -> Result<String, serde_json::Error> {
    // Inside a <script> element only `</` can end it early: JSON may write it `<\/`.
    let data = serde_json::to_string(plan)?.replace("</", "<\\/");
    let script = if !bundle.is_empty() {
        bundle.to_string()
    } else {
        "document.getElementById('atamp-action').textContent = 'The viewer bundle is missing: this atamp \
         was built without it. Run `make viewer` (Node 20 and npm), rebuild atamp, and write the page again.';"
            .to_string()
    };
    Ok(format!(
        r#"<!DOCTYPE html>
<html lang="en">
<head>
<meta charset="utf-8">
<meta name="viewport" content="width=device-width, initial-scale=1">
<title>{title}</title>
<style>
  html, body {{ margin: 0; height: 100%; font: 14px system-ui, sans-serif; background: #f4f4f0; }}
  #atamp-canvas {{ display: block; width: 100%; height: calc(100% - 64px); }}
  #atamp-bar {{ height: 64px; box-sizing: border-box; padding: 6px 12px; border-top: 1px solid #ccc; }}
  #atamp-bar .row {{ display: flex; gap: 12px; align-items: center; }}
  #atamp-time {{ flex: 1; }}
  #atamp-clock {{ font-variant-numeric: tabular-nums; min-width: 9em; text-align: right; }}
  #atamp-title {{ font-weight: 600; }}
  #atamp-action {{ color: #333; white-space: nowrap; overflow: hidden; text-overflow: ellipsis; }}
</style>
</head>
<body>
<canvas id="atamp-canvas"></canvas>
<div id="atamp-bar">
  <div class="row"><button id="atamp-play">play</button><input id="atamp-time" type="range" min="0" max="1" step="0.01" value="0"><span id="atamp-clock"></span></div>
  <div class="row"><span id="atamp-title"></span><span id="atamp-action"></span></div>
</div>
<script type="application/json" id="atamp-plan">{data}</script>
<script>{script}</script>
</body>
</html>
"#,
        title = html_escape(&plan.title),
    ))
}

fn html_escape(text: &str) -> String {
    text.replace('&', "&amp;").replace('<', "&lt;").replace('>', "&gt;")
}

#[cfg(test)]
mod tests {
    use atamp_tamp::viewer::{Floor, View, ViewerPlan};

    use super::page_with;

    fn plan(title: &str) -> ViewerPlan {
        ViewerPlan {
            title: title.to_string(),
            duration: 1.0,
            floor: Floor { centre: [0.0, 0.0], size: 2.0 },
            view: View { target: [0.0, 0.0, 0.5], distance: 2.5 },
            robots: Vec::new(),
            bodies: Vec::new(),
            actions: Vec::new(),
        }
    }

    #[test]
    fn a_binary_built_without_the_bundle_writes_a_page_that_says_so() {
        let page = page_with(&plan("Myopic: (load (mug))"), "").unwrap();
        assert!(page.contains("The viewer bundle is missing") && page.contains("make viewer"), "{page}");
        let page = page_with(&plan("Myopic"), "window.drawn = true;").unwrap();
        assert!(page.contains("<script>window.drawn = true;</script>"), "{page}");
        assert!(!page.contains("The viewer bundle is missing"), "{page}");
    }

    #[test]
    fn text_that_would_end_the_script_early_is_escaped() {
        let page = page_with(&plan("</script><b>x</b>"), "").unwrap();
        let data = page.split("id=\"atamp-plan\">").nth(1).unwrap().split("</script>").next().unwrap();
        assert!(data.contains("<\\/script>"), "{data}");
        let parsed: serde_json::Value = serde_json::from_str(data).unwrap();
        assert_eq!(parsed["title"], "</script><b>x</b>");
        assert!(page.contains("<title>&lt;/script&gt;&lt;b&gt;x&lt;/b&gt;</title>"), "{page}");
    }
}
