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
    // Inside a <script> element only `</` can end it early: JSON may write it `<\/`.
    let data = serde_json::to_string(plan)?.replace("</", "<\\/");
    let script = if has_bundle() {
        BUNDLE.to_string()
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
