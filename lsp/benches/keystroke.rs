//! How long `atamp lsp` takes to re-diagnose a 2,000-line domain after a keystroke: the server
//! runs in-process on a memory connection, a generated domain is opened, then a name in its last
//! action is typed one character at a time, each change waiting for its diagnostics. Prints the
//! median and the slowest; asserts nothing about speed.
//!
//! `cargo bench -p atamp-lsp --bench keystroke`

use std::time::{Duration, Instant};

use lsp_server::{Connection, Message, Notification, Request, RequestId};
use serde_json::{json, Value};

/// Actions in the generated domain: with its predicates, about 2,000 lines.
const ACTIONS: usize = 216;
/// Predicates the actions draw from.
const PREDICATES: usize = 60;
/// Keystrokes timed.
const KEYSTROKES: usize = 60;

/// A domain of `ACTIONS` actions over `PREDICATES` predicates, about 11 lines each, formatted as
/// `atamp fmt` writes files.
fn domain() -> String {
    let mut text = String::from(
        "(define (domain generated)\n  (:requirements :strips :typing :negative-preconditions)\n  (:types room item - object)\n  (:predicates\n",
    );
    for p in 0..PREDICATES {
        text.push_str(&format!("    (p{p} ?r - room ?i - item)\n"));
    }
    text.push_str("  )\n");
    for a in 0..ACTIONS {
        let (x, y, z) = (a % PREDICATES, (a * 7 + 3) % PREDICATES, (a * 13 + 5) % PREDICATES);
        text.push_str(&format!(
            "  (:action act{a}\n    :parameters (?r - room ?i - item)\n    :precondition (and\n      (p{x} ?r ?i)\n      (not (p{y} ?r ?i)))\n    :effect (and\n      (p{y} ?r ?i)\n      (not (p{x} ?r ?i))\n      (p{z} ?r ?i)))\n"
        ));
    }
    text.push_str(")\n");
    text
}

fn send(connection: &Connection, message: Message) {
    connection.sender.send(message).unwrap_or_else(|_| std::process::exit(1));
}

/// Waits for the next diagnostics, skipping any other message.
fn diagnostics(connection: &Connection) -> Vec<Value> {
    loop {
        let message = connection
            .receiver
            .recv_timeout(Duration::from_secs(60))
            .unwrap_or_else(|_| std::process::exit(1));
        if let Message::Notification(n) = message {
            if n.method == "textDocument/publishDiagnostics" {
                return n.params["diagnostics"].as_array().cloned().unwrap_or_default();
            }
        }
    }
}

fn main() {
    let (server, client) = Connection::memory();
    let thread = std::thread::spawn(move || atamp_lsp::serve(server).is_ok());
    let initialize = json!({"processId": null, "rootUri": null, "capabilities": {}});
    send(&client, Message::Request(Request::new(RequestId::from(1), "initialize".into(), initialize)));
    let _ = client.receiver.recv();
    send(&client, Message::Notification(Notification::new("initialized".into(), json!({}))));

    let folder = std::env::temp_dir().join(format!("atamp-lsp-keystroke-{}", std::process::id()));
    let _ = std::fs::create_dir_all(&folder);
    let path = folder.join("generated.atamp");
    let text = domain();
    let _ = std::fs::write(&path, &text);
    let uri = format!("file://{}", path.display());
    let lines = text.lines().count();
    let opened = Instant::now();
    let open = json!({"textDocument": {"uri": uri, "languageId": "atamp", "version": 1, "text": text}});
    send(&client, Message::Notification(Notification::new("textDocument/didOpen".into(), open)));
    let first = diagnostics(&client);
    let open_time = opened.elapsed();

    // Type `q` after the last action's first predicate, character by character: `p0q`, `p0qq`, …,
    // each an unknown predicate until the line is whole again.
    let line = lines - 7;
    let column = text.lines().nth(line).and_then(|l| l.find(" ?r")).unwrap_or(0);
    let mut times = Vec::with_capacity(KEYSTROKES);
    for k in 0..KEYSTROKES {
        let at = json!({"line": line, "character": column + k});
        let change = json!({
            "textDocument": {"uri": uri, "version": 2 + k},
            "contentChanges": [{"range": {"start": at, "end": at}, "text": "q"}],
        });
        let began = Instant::now();
        send(&client, Message::Notification(Notification::new("textDocument/didChange".into(), change)));
        let found = diagnostics(&client);
        times.push(began.elapsed());
        if found.is_empty() {
            eprintln!("keystroke: the edit made no diagnostic; the bench is not typing where it means to");
        }
    }
    send(&client, Message::Request(Request::new(RequestId::from(2), "shutdown".into(), Value::Null)));
    let _ = client.receiver.recv();
    send(&client, Message::Notification(Notification::new("exit".into(), Value::Null)));
    let _ = thread.join();
    let _ = std::fs::remove_dir_all(&folder);

    times.sort();
    let ms = |d: Duration| d.as_secs_f64() * 1e3;
    println!(
        "keystroke: {lines}-line domain ({} bytes), {} diagnostics when opened",
        text.len(),
        first.len()
    );
    println!("  open and diagnose: {:.1} ms", ms(open_time));
    println!(
        "  keystroke to diagnostics: median {:.2} ms, p90 {:.2} ms, max {:.2} ms over {KEYSTROKES} keystrokes (target: median <= 20 ms)",
        ms(times[times.len() / 2]),
        ms(times[times.len() * 9 / 10]),
        ms(times[times.len() - 1])
    );
}
