// The atamp extension's client: runs `atamp lsp` over stdio for .atamp and .pddl files.
"use strict";

const vscode = require("vscode");
const { LanguageClient } = require("vscode-languageclient/node");

// One server serves both languages, and untitled buffers too, so that a pasted domain is checked
// before it is saved.
const DOCUMENT_SELECTOR = [
  { scheme: "file", language: "atamp" },
  { scheme: "file", language: "pddl" },
  { scheme: "untitled", language: "atamp" },
  { scheme: "untitled", language: "pddl" },
];

// Changing any of these needs a new server process: they are read only when it starts.
const RESTART_SETTINGS = ["atamp.server.path", "atamp.server.extraArgs", "atamp.book.url"];

/** @type {LanguageClient | undefined} */
let client;

/** How to start the server: `<atamp.server.path> lsp <atamp.server.extraArgs…>` on stdio. */
function serverExecutable(settings) {
  const command = settings.get("server.path", "atamp") || "atamp";
  const extraArgs = settings.get("server.extraArgs", []);
  const executable = { command, args: ["lsp", ...extraArgs] };
  return { run: executable, debug: executable };
}

/** What the server is told at `initialize`; an empty book URL leaves the server's own default. */
function initializationOptions(settings) {
  const bookUrl = settings.get("book.url", "");
  return bookUrl ? { bookUrl } : {};
}

async function startClient() {
  const settings = vscode.workspace.getConfiguration("atamp");
  const serverOptions = serverExecutable(settings);
  const clientOptions = {
    documentSelector: DOCUMENT_SELECTOR,
    initializationOptions: initializationOptions(settings),
    // No `synchronize.fileEvents`: the server registers its own watcher for the files a domain
    // imports (workspace/didChangeWatchedFiles), and a second one would report each change twice.
  };
  // The id "atamp" makes the client read `atamp.trace.server` for its message log.
  client = new LanguageClient("atamp", "atamp", serverOptions, clientOptions);
  try {
    await client.start();
  } catch (error) {
    const command = serverOptions.run.command;
    const choice = await vscode.window.showErrorMessage(
      `Could not start the atamp language server \`${command} lsp\`: ${error.message}. ` +
        "Set atamp.server.path to the atamp executable.",
      "Open Settings",
    );
    if (choice === "Open Settings") {
      vscode.commands.executeCommand("workbench.action.openSettings", "atamp.server");
    }
    client = undefined;
  }
}

async function stopClient() {
  if (client) {
    const stopping = client;
    client = undefined;
    await stopping.stop();
  }
}

async function restartClient() {
  await stopClient();
  await startClient();
}

async function activate(context) {
  context.subscriptions.push(
    vscode.commands.registerCommand("atamp.restartServer", restartClient),
    // The handler returns the restart so that a caller can wait for it; VS Code ignores it.
    vscode.workspace.onDidChangeConfiguration((change) =>
      RESTART_SETTINGS.some((setting) => change.affectsConfiguration(setting)) ? restartClient() : undefined,
    ),
  );
  await startClient();
}

function deactivate() {
  return stopClient();
}

module.exports = { activate, deactivate };
