// The client without VS Code: extension.js loaded against stand-ins for the `vscode` API and the
// language client, to check the command it starts, what it tells the server, and its restarts.
"use strict";

const test = require("node:test");
const assert = require("node:assert");
const Module = require("node:module");
const path = require("node:path");

const EXTENSION_ROOT = path.join(__dirname, "..");
const EXTENSION_PATH = path.join(EXTENSION_ROOT, "extension.js");

/**
 * A fresh copy of extension.js whose `vscode` reads `settings` (keys like "atamp.server.path",
 * changeable between calls) and whose LanguageClient records each client it makes.
 */
function loadExtension(settings, { startFails = false } = {}) {
  const world = { clients: [], commands: new Map(), onConfigurationChange: [], errors: [] };
  const disposable = { dispose() {} };
  const vscode = {
    workspace: {
      getConfiguration: (section) => ({
        get: (key, fallback) => {
          const name = `${section}.${key}`;
          return name in settings ? settings[name] : fallback;
        },
      }),
      onDidChangeConfiguration: (handler) => {
        world.onConfigurationChange.push(handler);
        return disposable;
      },
    },
    commands: {
      registerCommand: (name, handler) => {
        world.commands.set(name, handler);
        return disposable;
      },
      executeCommand: async () => undefined,
    },
    window: {
      showErrorMessage: async (message) => {
        world.errors.push(message);
        return undefined;
      },
    },
  };
  class LanguageClient {
    constructor(id, name, serverOptions, clientOptions) {
      Object.assign(this, { id, name, serverOptions, clientOptions, running: false });
      world.clients.push(this);
    }
    async start() {
      if (startFails) throw new Error("spawn atamp ENOENT");
      this.running = true;
    }
    async stop() {
      this.running = false;
    }
  }
  const originalLoad = Module._load;
  Module._load = function (request, ...rest) {
    if (request === "vscode") return vscode;
    if (request === "vscode-languageclient/node") return { LanguageClient };
    return originalLoad.call(this, request, ...rest);
  };
  try {
    delete require.cache[EXTENSION_PATH];
    return { extension: require(EXTENSION_PATH), world };
  } finally {
    Module._load = originalLoad;
  }
}

const context = () => ({ subscriptions: [] });
const changed = (...names) => ({ affectsConfiguration: (name) => names.includes(name) });

test("by default it runs `atamp lsp` for atamp and PDDL files and sends no book URL", async () => {
  const { extension, world } = loadExtension({});
  await extension.activate(context());
  assert.strictEqual(world.clients.length, 1);
  const [client] = world.clients;
  assert.strictEqual(client.id, "atamp");
  assert.deepStrictEqual(client.serverOptions.run, { command: "atamp", args: ["lsp"] });
  assert.deepStrictEqual(client.serverOptions.debug, client.serverOptions.run);
  assert.deepStrictEqual(client.clientOptions.initializationOptions, {});
  const languages = new Set(client.clientOptions.documentSelector.map((filter) => filter.language));
  assert.deepStrictEqual([...languages].sort(), ["atamp", "pddl"]);
  assert.ok(client.running);
});

test("the settings choose the executable, its extra arguments and the book URL", async () => {
  const settings = {
    "atamp.server.path": "/opt/atamp/bin/atamp",
    "atamp.server.extraArgs": ["--log", "debug"],
    "atamp.book.url": "file:///work/atamp/book/book/",
  };
  const { extension, world } = loadExtension(settings);
  await extension.activate(context());
  const [client] = world.clients;
  assert.deepStrictEqual(client.serverOptions.run, {
    command: "/opt/atamp/bin/atamp",
    args: ["lsp", "--log", "debug"],
  });
  assert.deepStrictEqual(client.clientOptions.initializationOptions, {
    bookUrl: "file:///work/atamp/book/book/",
  });
});

test("changing a server setting restarts the server with it; other settings do not", async () => {
  const settings = {};
  const { extension, world } = loadExtension(settings);
  await extension.activate(context());
  const [onChange] = world.onConfigurationChange;
  await onChange(changed("editor.tabSize"));
  assert.strictEqual(world.clients.length, 1);
  settings["atamp.server.path"] = "./target/release/atamp";
  await onChange(changed("atamp.server.path"));
  assert.strictEqual(world.clients.length, 2);
  assert.ok(!world.clients[0].running, "the old server was not stopped");
  assert.strictEqual(world.clients[1].serverOptions.run.command, "./target/release/atamp");
  await world.commands.get("atamp.restartServer")();
  assert.strictEqual(world.clients.length, 3);
  await extension.deactivate();
  assert.ok(!world.clients[2].running, "deactivate left the server running");
});

test("a server that cannot start is reported with the setting that fixes it", async () => {
  const { extension, world } = loadExtension({ "atamp.server.path": "atampp" }, { startFails: true });
  await extension.activate(context());
  assert.strictEqual(world.errors.length, 1);
  assert.match(world.errors[0], /`atampp lsp`/);
  assert.match(world.errors[0], /atamp\.server\.path/);
  await extension.deactivate();
});

test("the manifest contributes every setting the client reads, with the same defaults", () => {
  const manifest = require(path.join(EXTENSION_ROOT, "package.json"));
  const properties = manifest.contributes.configuration.properties;
  assert.strictEqual(properties["atamp.server.path"].default, "atamp");
  assert.deepStrictEqual(properties["atamp.server.extraArgs"].default, []);
  assert.strictEqual(properties["atamp.book.url"].default, "");
  const extensions = manifest.contributes.languages.flatMap((language) => language.extensions);
  assert.deepStrictEqual(extensions.sort(), [".atamp", ".pddl"]);
  const commands = manifest.contributes.commands.map((command) => command.command);
  assert.deepStrictEqual(commands, ["atamp.restartServer"]);
});
