//! `atamp lsp` driven over stdio as an editor drives it: the handshake, diagnostics on open and
//! change (and after a file on disk changes), hover, definition, references, completion,
//! signature help, formatting, rename, quick fixes, outline, semantic tokens and shutdown, on the
//! shipped NAMO domain and on broken files.

mod support;

use std::path::{Path, PathBuf};

use serde_json::{json, Value};
use support::lsp::{position, uri, Client};

/// A copy of the shipped NAMO domain's `.atamp` files in a scratch folder (no results).
fn namo_copy(test: &str) -> PathBuf {
    let folder = support::cli::scratch("lsp", test);
    let shipped = Path::new(env!("CARGO_MANIFEST_DIR")).join("domains/namo");
    for entry in std::fs::read_dir(&shipped).unwrap().flatten() {
        let path = entry.path();
        if path.extension().is_some_and(|e| e == "atamp") {
            std::fs::copy(&path, folder.join(path.file_name().unwrap())).unwrap();
        }
    }
    folder
}

/// A server with a copy of NAMO's domain open, its clean diagnostics taken: the client, the
/// folder, the domain's text and its URI.
fn open_namo(test: &str) -> (Client, PathBuf, String, String) {
    let folder = namo_copy(test);
    let path = folder.join("namo.atamp");
    let text = std::fs::read_to_string(&path).unwrap();
    let uri = uri(&path);
    let mut client = start();
    client.open(&uri, &text);
    assert_eq!(client.diagnostics(&uri), Vec::<Value>::new());
    (client, folder, text, uri)
}

fn start() -> Client {
    let capabilities = json!({
        "general": {"positionEncodings": ["utf-16"]},
        "workspace": {"didChangeWatchedFiles": {"dynamicRegistration": true}},
    });
    let (client, result) = Client::start(capabilities, json!({"bookUrl": "https://atamp.example/book"}));
    assert_eq!(result["capabilities"]["positionEncoding"], "utf-16");
    client
}

fn at(uri: &str, position: Value) -> Value {
    json!({"textDocument": {"uri": uri}, "position": position})
}

fn codes(diagnostics: &[Value]) -> Vec<String> {
    diagnostics.iter().map(|d| d["code"].as_str().unwrap_or_default().to_string()).collect()
}

#[test]
fn a_clean_domain_has_no_diagnostics_and_every_feature_answers() {
    let folder = namo_copy("clean");
    let path = folder.join("namo.atamp");
    let text = std::fs::read_to_string(&path).unwrap();
    let uri = uri(&path);
    let mut client = start();
    // The server asks to be told of changes on disk, since the client can register watchers.
    let registration = client.next("a registration", |m| m["method"] == "client/registerCapability");
    assert!(registration.to_string().contains("**/*.atamp"), "{registration}");
    client.open(&uri, &text);
    assert_eq!(client.diagnostics(&uri), Vec::<Value>::new());

    // Hover: a predicate's signature and where it is declared.
    let hover = client.request("textDocument/hover", at(&uri, position(&text, ":effect (reached ?b)", 11)));
    let shown = hover["contents"]["value"].as_str().unwrap();
    assert!(shown.contains("(reached ?b - block)") && shown.contains("predicate"), "{shown}");
    // … a variable's type, and a builtin's documentation from the stdlib.
    let hover = client.request("textDocument/hover", at(&uri, position(&text, "(in-way ?o ?b)", 9)));
    assert!(hover["contents"]["value"].as_str().unwrap().contains("?o - block"), "{hover}");
    let hover = client.request("textDocument/hover", at(&uri, position(&text, "(std/near-pose", 3)));
    let shown = hover["contents"]["value"].as_str().unwrap();
    assert!(shown.contains("std/samplers") && shown.contains("drawn uniformly"), "{shown}");
    let hover = client.request("textDocument/hover", at(&uri, position(&text, ":typing", 2)));
    assert!(hover["contents"]["value"].as_str().unwrap().contains("Typed objects"), "{hover}");

    // Definition: the type `block` in a parameter list goes to `(:types block …)`.
    let definition =
        client.request("textDocument/definition", at(&uri, position(&text, "(?o - block ?b", 7)));
    let declared = position(&text, "block - movable", 0);
    assert_eq!(definition[0]["uri"], uri);
    assert_eq!(definition[0]["range"]["start"], declared);
    // A builtin's definition opens the stdlib module that declares it.
    let definition =
        client.request("textDocument/definition", at(&uri, position(&text, "(std/near-pose", 3)));
    let target = definition[0]["uri"].as_str().unwrap().trim_start_matches("file://").to_string();
    assert!(std::fs::read_to_string(target).unwrap().contains("(near-pose ?o - object"));

    // References: the test `in-way` is declared once and used in both actions and its effect.
    let references = client.request(
        "textDocument/references",
        json!({"textDocument": {"uri": uri}, "position": position(&text, "(in-way ?o ?b)", 2), "context": {"includeDeclaration": true}}),
    );
    assert_eq!(references.as_array().unwrap().len(), text.matches("(in-way ").count());

    // Signature help inside a call, on its second argument.
    let help = client.request("textDocument/signatureHelp", at(&uri, position(&text, "(in-way ?o ?b)", 11)));
    assert_eq!(help["signatures"][0]["label"], "(in-way ?o - block ?b - block)");
    assert_eq!(help["activeParameter"], 1);

    // Outline and semantic tokens.
    let outline = client.request("textDocument/documentSymbol", json!({"textDocument": {"uri": uri}}));
    let names: Vec<&str> = outline.as_array().unwrap().iter().map(|s| s["name"].as_str().unwrap()).collect();
    assert_eq!(names, ["namo", "namo-random", "namo-reach", "namo-graph"]);
    assert!(outline[0]["children"].to_string().contains("\"move-aside\""));
    let tokens = client.request("textDocument/semanticTokens/full", json!({"textDocument": {"uri": uri}}));
    let data = tokens["data"].as_array().unwrap();
    assert!(data.len() > 500 && data.len() % 5 == 0, "{} numbers", data.len());

    // The shipped file is formatted already: no edit.
    let options = json!({"tabSize": 2, "insertSpaces": true});
    let edits =
        client.request("textDocument/formatting", json!({"textDocument": {"uri": uri}, "options": options}));
    assert_eq!(edits, json!([]));
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn completion_offers_what_fits_the_context() {
    let (mut client, _folder, text, uri) = open_namo("completion");
    let labels = |client: &mut Client, position: Value| -> Vec<String> {
        let items = client.request("textDocument/completion", at(&uri, position));
        items.as_array().unwrap().iter().map(|i| i["label"].as_str().unwrap().to_string()).collect()
    };
    // At the head of a condition: predicates and operators, filtered by what is typed.
    let heads = labels(&mut client, position(&text, "(forall (?x - block) (not (blocks-access", 29));
    assert!(heads.contains(&"blocks-access".to_string()), "{heads:?}");
    assert!(!heads.contains(&"reached".to_string()), "{heads:?}");
    // After `-`: types.
    let types = labels(&mut client, position(&text, "(?o - block ?b", 6));
    assert!(types.contains(&"block".to_string()) && types.contains(&"movable".to_string()), "{types:?}");
    // Requirement flags, and stdlib builtins after `std/`.
    let flags = labels(&mut client, position(&text, ":typing", 2));
    assert_eq!(flags, [":typing"]);
    let builtins = labels(&mut client, position(&text, "(std/near-pose", 9));
    assert!(builtins.contains(&"std/near-pose".to_string()), "{builtins:?}");
    // A variable after `?`.
    let variables = labels(&mut client, position(&text, "(in-way ?o ?b)", 8));
    assert!(variables.contains(&"?o".to_string()), "{variables:?}");
    // Section keywords inside a domain, in a half-typed file that does not parse.
    let half = text.replacen("  (:predicates", "  (:pre)\n  (:predicates", 1);
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": half}]}),
    );
    assert!(!client.diagnostics(&uri).is_empty());
    let sections = labels(&mut client, position(&half, "(:pre)\n", 5));
    assert_eq!(sections, [":predicates"]);
    // Objects of the parameter's type as arguments: `pose` takes a body, so the robot and the
    // scene's blocks, not the types.
    let arguments = labels(&mut client, position(&half, "(= (pose robot)", 9));
    assert!(
        arguments.contains(&"robot".to_string()) && arguments.contains(&"b10".to_string()),
        "{arguments:?}"
    );
    assert!(!arguments.contains(&"block".to_string()), "{arguments:?}");
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn a_broken_name_is_diagnosed_as_check_does_and_its_quick_fix_repairs_it() {
    let (mut client, folder, text, uri) = open_namo("broken");
    let path = folder.join("namo.atamp");
    // Misspell the predicate of `reach`'s effect, as an edit of that range.
    let start = position(&text, ":effect (reached ?b)", 9);
    let end = position(&text, ":effect (reached ?b)", 16);
    let change = json!({"range": {"start": start, "end": end}, "text": "reachd"});
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2}, "contentChanges": [change]}),
    );
    let diagnostics = client.diagnostics(&uri);
    assert_eq!(codes(&diagnostics), ["atamp::resolve::unknown_predicate"]);
    let diagnostic = &diagnostics[0];
    assert_eq!(diagnostic["severity"], 1);
    assert_eq!(diagnostic["range"]["start"], start);
    assert_eq!(diagnostic["message"], "unknown predicate `reachd`");
    assert_eq!(diagnostic["relatedInformation"][0]["message"], "help: did you mean `reached`?");
    let link = diagnostic["codeDescription"]["href"].as_str().unwrap();
    assert_eq!(link, "https://atamp.example/book/reference/diagnostics.html#atampresolveunknown_predicate");
    // The same diagnostic as `atamp check` prints for the file on disk.
    let broken = text.replacen(":effect (reached ?b)", ":effect (reachd ?b)", 1);
    std::fs::write(&path, &broken).unwrap();
    let check = support::cli::atamp(&["check", folder.to_str().unwrap()]);
    let printed = support::cli::text(&check.stderr) + &support::cli::text(&check.stdout);
    assert!(
        printed.contains("atamp::resolve::unknown_predicate")
            && printed.contains("unknown predicate `reachd`"),
        "{printed}"
    );

    // The quick fix replaces the name with the suggestion.
    let actions = client.request(
        "textDocument/codeAction",
        json!({"textDocument": {"uri": uri}, "range": {"start": start, "end": start}, "context": {"diagnostics": diagnostics}}),
    );
    assert_eq!(actions[0]["title"], "Change to `reached`");
    assert_eq!(actions[0]["kind"], "quickfix");
    let edit = &actions[0]["edit"]["changes"][uri.as_str()][0];
    assert_eq!(edit["newText"], "reached");
    assert_eq!(edit["range"]["start"], start);

    // An unused requirement's fix removes it.
    let flagged = text.replacen(":action-costs)", ":action-costs\n    :derived-predicates)", 1);
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 3}, "contentChanges": [{"text": flagged}]}),
    );
    let diagnostics = client.diagnostics(&uri);
    assert_eq!(codes(&diagnostics), ["atamp::requirements::unused"]);
    assert_eq!(diagnostics[0]["severity"], 2);
    let actions = client.request(
        "textDocument/codeAction",
        json!({"textDocument": {"uri": uri}, "range": diagnostics[0]["range"], "context": {"diagnostics": []}}),
    );
    assert_eq!(actions[0]["title"], "Remove `:derived-predicates`");
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn rename_rewrites_every_file_of_the_unit_ignoring_case() {
    let (mut client, folder, text, uri) = open_namo("rename");
    // `block` is the type of every parameter, and the wall scene's objects are blocks too.
    let prepared =
        client.request("textDocument/prepareRename", at(&uri, position(&text, "block - movable", 1)));
    assert_eq!(prepared["start"], position(&text, "block - movable", 0));
    let edit = client.request(
        "textDocument/rename",
        json!({"textDocument": {"uri": uri}, "position": position(&text, "block - movable", 1), "newName": "crate"}),
    );
    let changes = edit["changes"].as_object().unwrap();
    let in_domain = changes[&uri].as_array().unwrap().len();
    let written = text.to_ascii_lowercase().matches("- block").count() + 1;
    assert!(in_domain >= written, "{in_domain} edits, {written} places");
    let wall = support::lsp::uri(&folder.join("wall.atamp"));
    assert!(changes.contains_key(&wall), "{:?}", changes.keys().collect::<Vec<_>>());
    // A name that is not a name is refused with a message; a builtin cannot be renamed.
    let refused = client.request_raw(
        "textDocument/rename",
        json!({"textDocument": {"uri": uri}, "position": position(&text, "block - movable", 1), "newName": "two words"}),
    );
    assert!(refused["error"]["message"].as_str().unwrap().contains("is not a name"), "{refused}");
    let builtin =
        client.request("textDocument/prepareRename", at(&uri, position(&text, "(std/near-pose", 3)));
    assert_eq!(builtin, Value::Null);
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn files_of_a_unit_are_rechecked_when_the_domain_changes_in_the_editor_or_on_disk() {
    let folder = namo_copy("watched");
    let domain = folder.join("namo.atamp");
    let scene = folder.join("wall.atamp");
    let domain_text = std::fs::read_to_string(&domain).unwrap();
    let scene_text = std::fs::read_to_string(&scene).unwrap();
    let (domain_uri, scene_uri) = (uri(&domain), uri(&scene));
    let mut client = start();
    client.open(&scene_uri, &scene_text);
    assert_eq!(client.diagnostics(&scene_uri), Vec::<Value>::new());
    // On disk: rename the type `block` in the domain; the scene's objects now name no type.
    std::fs::write(&domain, domain_text.replace("block", "crate")).unwrap();
    client.notify("workspace/didChangeWatchedFiles", json!({"changes": [{"uri": domain_uri, "type": 2}]}));
    let diagnostics = client.diagnostics(&scene_uri);
    assert!(codes(&diagnostics).contains(&"atamp::resolve::unknown_type".to_string()), "{diagnostics:?}");
    // In the editor: open the domain with the original text; the scene checks cleanly again.
    client.open(&domain_uri, &domain_text);
    loop {
        if client.diagnostics(&scene_uri).is_empty() {
            break;
        }
    }
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn utf8_positions_are_used_when_the_client_offers_them() {
    let folder = support::cli::scratch("lsp", "utf8");
    let path = folder.join("d.atamp");
    // `é` is two bytes in UTF-8 and one unit in UTF-16: the error's column tells them apart.
    let text = "; é\n(define (domain d) (:predicates (p)) (:action a :parameters () :precondition (é-q) :effect (p)))\n";
    std::fs::write(&path, text).unwrap();
    let (mut client, result) =
        Client::start(json!({"general": {"positionEncodings": ["utf-8", "utf-16"]}}), json!(null));
    assert_eq!(result["capabilities"]["positionEncoding"], "utf-8");
    let uri = uri(&path);
    client.open(&uri, text);
    let diagnostics = client.diagnostics(&uri);
    assert!(!diagnostics.is_empty());
    let line = text.lines().nth(1).unwrap();
    let byte_column = line.find("(é-q)").unwrap() + 1;
    assert!(diagnostics.iter().any(|d| d["range"]["start"]["character"] == byte_column), "{diagnostics:?}");
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn an_imported_module_changed_in_the_editor_rechecks_the_domain_that_imports_it() {
    let root = support::cli::scratch("lsp", "imports");
    std::fs::create_dir_all(root.join("lib")).unwrap();
    std::fs::create_dir_all(root.join("dom")).unwrap();
    let module = "(define (module my/tools)\n  (:builtin (near ?x - object ?y - object) - bool\n    :doc \"Whether ?x is near ?y.\"))\n";
    let domain = "(define (domain d)\n  (:requirements :typing)\n  (:import \"../lib/m.atamp\")\n  (:types thing)\n  (:test (close ?a - thing ?b - thing) (my/near ?a ?b))\n  (:predicates (done))\n  (:action a :parameters (?a - thing ?b - thing) :precondition (close ?a ?b) :effect (done)))\n";
    std::fs::write(root.join("lib/m.atamp"), module).unwrap();
    std::fs::write(root.join("dom/dom.atamp"), domain).unwrap();
    let (module_uri, domain_uri) = (uri(&root.join("lib/m.atamp")), uri(&root.join("dom/dom.atamp")));
    let mut client = start();
    client.open(&domain_uri, domain);
    assert_eq!(client.diagnostics(&domain_uri), Vec::<Value>::new());
    // The user's own builtin: its signature and `:doc` on hover, its declaration on definition.
    let hover = client.request("textDocument/hover", at(&domain_uri, position(domain, "(my/near", 3)));
    let shown = hover["contents"]["value"].as_str().unwrap();
    assert!(
        shown.contains("(my/near ?x - object ?y - object) - bool")
            && shown.contains("Whether ?x is near ?y."),
        "{shown}"
    );
    let definition =
        client.request("textDocument/definition", at(&domain_uri, position(domain, "(my/near", 3)));
    assert_eq!(definition[0]["uri"], module_uri);
    // Renaming the builtin in the module, in the editor, breaks the domain that imports it.
    client.open(&module_uri, module);
    let renamed = module.replace("(near ", "(nearby ");
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": module_uri, "version": 2}, "contentChanges": [{"text": renamed}]}),
    );
    // (Opening the module re-published the domain's clean diagnostics; the change's come after.)
    let diagnostics = loop {
        let diagnostics = client.diagnostics(&domain_uri);
        if !diagnostics.is_empty() {
            break diagnostics;
        }
    };
    assert_eq!(codes(&diagnostics), ["atamp::resolve::unknown_builtin"]);
    assert_eq!(diagnostics[0]["relatedInformation"][0]["message"], "help: did you mean `my/nearby`?");
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn formatting_and_syntax_fixes_edit_a_messy_file() {
    let folder = support::cli::scratch("lsp", "format");
    let path = folder.join("d.atamp");
    let messy = "(define (domain d)\n(:predicates (p) (q))\n   (:action a :parameters () :precondition (p) :effect (q)))\n";
    std::fs::write(&path, messy).unwrap();
    let uri = uri(&path);
    let mut client = start();
    client.open(&uri, messy);
    assert_eq!(client.diagnostics(&uri), Vec::<Value>::new());
    let options = json!({"tabSize": 2, "insertSpaces": true});
    let edits =
        client.request("textDocument/formatting", json!({"textDocument": {"uri": uri}, "options": options}));
    let formatted = atamp_lang::fmt::format(messy).unwrap();
    assert_ne!(formatted, messy);
    assert_eq!(edits.as_array().unwrap().len(), 1);
    assert_eq!(edits[0]["newText"], formatted);
    assert_eq!(edits[0]["range"]["start"], json!({"line": 0, "character": 0}));
    // A stray `)`: diagnosed at the parenthesis, and its fix removes it.
    let stray = messy.replacen("(q))", "(q)))", 1);
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": stray}]}),
    );
    let diagnostics = client.diagnostics(&uri);
    assert!(
        codes(&diagnostics).contains(&"atamp::parse::unexpected_close_paren".to_string()),
        "{diagnostics:?}"
    );
    let stray_at = diagnostics.iter().find(|d| d["code"] == "atamp::parse::unexpected_close_paren").unwrap()
        ["range"]
        .clone();
    let actions = client.request(
        "textDocument/codeAction",
        json!({"textDocument": {"uri": uri}, "range": stray_at, "context": {"diagnostics": []}}),
    );
    let fix = actions.as_array().unwrap().iter().find(|a| a["title"] == "Remove this `)`").unwrap();
    assert_eq!(fix["edit"]["changes"][uri.as_str()][0]["newText"], "");
    // Formatting a file that does not parse changes nothing.
    let edits =
        client.request("textDocument/formatting", json!({"textDocument": {"uri": uri}, "options": options}));
    assert_eq!(edits, Value::Null);
    assert_eq!(client.shutdown(), Some(0));
}

#[test]
fn an_import_of_a_device_is_diagnosed_without_reading_it() {
    let folder = support::cli::scratch("lsp", "device");
    let path = folder.join("d.atamp");
    let text = "(define (domain d) (:import \"/dev/zero\") (:predicates (p)))\n";
    std::fs::write(&path, text).unwrap();
    let uri = uri(&path);
    let mut client = start();
    client.open(&uri, text);
    let diagnostics = client.diagnostics(&uri);
    assert_eq!(codes(&diagnostics), ["atamp::resolve::unresolved_import"]);
    assert!(diagnostics[0]["message"].as_str().unwrap().contains("not a regular file"), "{diagnostics:?}");
    assert_eq!(client.shutdown(), Some(0));
}
