//! The server's loop: the initialize handshake (capabilities, the position encoding, the book's
//! address), then each request and notification dispatched to its module until shutdown.

use std::collections::BTreeSet;
use std::path::{Path, PathBuf};

use lsp_server::{Connection, ErrorCode, Message, Notification, Request, RequestId, Response};
use lsp_types::notification::{
    DidChangeTextDocument, DidChangeWatchedFiles, DidCloseTextDocument, DidOpenTextDocument,
    Notification as _, PublishDiagnostics,
};
use lsp_types::request::{
    CodeActionRequest, Completion, DocumentSymbolRequest, Formatting, GotoDefinition, HoverRequest,
    PrepareRenameRequest, References, RegisterCapability, Rename, Request as _, SemanticTokensFullRequest,
    SignatureHelpRequest,
};
use lsp_types::{
    CodeActionProviderCapability, CompletionOptions, DidChangeWatchedFilesRegistrationOptions,
    FileSystemWatcher, GlobPattern, HoverProviderCapability, InitializeParams, InitializeResult, OneOf,
    Position, PublishDiagnosticsParams, Registration, RegistrationParams, RenameOptions,
    SemanticTokensFullOptions, SemanticTokensOptions, SemanticTokensServerCapabilities, ServerCapabilities,
    ServerInfo, SignatureHelpOptions, TextDocumentContentChangeEvent, TextDocumentSyncCapability,
    TextDocumentSyncKind, TextEdit, Uri,
};
use serde::de::DeserializeOwned;
use serde_json::Value;

use crate::encoding::{Encoding, LineMap};
use crate::workspace::{Analysis, Document, Workspace};

/// Why the server stopped other than by the client's `shutdown` and `exit`.
pub type Error = Box<dyn std::error::Error + Send + Sync>;

/// The server's state.
struct Server {
    connection: Connection,
    workspace: Workspace,
    /// The book's base address, from `initializationOptions.bookUrl`.
    book: Option<String>,
    /// The URIs the client opened documents under, by path (diagnostics go back under them).
    uris: std::collections::BTreeMap<PathBuf, Uri>,
    /// The files diagnostics were last published for, to clear those that have none now.
    published: BTreeSet<PathBuf>,
}

/// Serves one client on `connection` until it shuts the server down.
pub fn serve(connection: Connection) -> Result<(), Error> {
    let (id, params) = connection.initialize_start()?;
    let params: InitializeParams = serde_json::from_value(params)?;
    let offered = params.capabilities.general.as_ref().and_then(|g| g.position_encodings.as_deref());
    let encoding = Encoding::negotiate(offered);
    let book = params
        .initialization_options
        .as_ref()
        .and_then(|options| options.get("bookUrl"))
        .and_then(Value::as_str)
        .map(str::to_string);
    let result = InitializeResult {
        capabilities: capabilities(encoding),
        server_info: Some(ServerInfo {
            name: "atamp".into(),
            version: Some(env!("CARGO_PKG_VERSION").into()),
        }),
    };
    connection.initialize_finish(id, serde_json::to_value(result)?)?;
    let watches = params
        .capabilities
        .workspace
        .as_ref()
        .and_then(|w| w.did_change_watched_files.as_ref())
        .and_then(|w| w.dynamic_registration)
        .unwrap_or(false);
    let mut server = Server {
        connection,
        workspace: Workspace::new(encoding),
        book,
        uris: Default::default(),
        published: BTreeSet::new(),
    };
    if watches {
        server.watch_files()?;
    }
    server.run()
}

fn capabilities(encoding: Encoding) -> ServerCapabilities {
    ServerCapabilities {
        position_encoding: Some(encoding.kind()),
        text_document_sync: Some(TextDocumentSyncCapability::Kind(TextDocumentSyncKind::INCREMENTAL)),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        definition_provider: Some(OneOf::Left(true)),
        references_provider: Some(OneOf::Left(true)),
        rename_provider: Some(OneOf::Right(RenameOptions {
            prepare_provider: Some(true),
            work_done_progress_options: Default::default(),
        })),
        completion_provider: Some(CompletionOptions {
            trigger_characters: Some(["(", ":", "?", "/"].map(String::from).to_vec()),
            ..CompletionOptions::default()
        }),
        signature_help_provider: Some(SignatureHelpOptions {
            trigger_characters: Some(["(", " "].map(String::from).to_vec()),
            retrigger_characters: None,
            work_done_progress_options: Default::default(),
        }),
        document_formatting_provider: Some(OneOf::Left(true)),
        document_symbol_provider: Some(OneOf::Left(true)),
        semantic_tokens_provider: Some(SemanticTokensServerCapabilities::SemanticTokensOptions(
            SemanticTokensOptions {
                legend: crate::semantic::legend(),
                full: Some(SemanticTokensFullOptions::Bool(true)),
                range: None,
                work_done_progress_options: Default::default(),
            },
        )),
        code_action_provider: Some(CodeActionProviderCapability::Simple(true)),
        ..ServerCapabilities::default()
    }
}

impl Server {
    fn run(&mut self) -> Result<(), Error> {
        while let Ok(message) = self.connection.receiver.recv() {
            match message {
                Message::Request(request) => {
                    if self.connection.handle_shutdown(&request)? {
                        return Ok(());
                    }
                    let id = request.id.clone();
                    // A bug in one handler must not take the editor's server down with it: the
                    // request fails and the next one is served.
                    let outcome =
                        std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| self.request(request)));
                    let response = outcome.unwrap_or_else(|_| {
                        Response::new_err(
                            id,
                            ErrorCode::InternalError as i32,
                            "atamp lsp: internal error".into(),
                        )
                    });
                    self.connection.sender.send(Message::Response(response))?;
                }
                Message::Notification(notification) => {
                    let outcome = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        self.notification(notification)
                    }));
                    if let Ok(result) = outcome {
                        result?;
                    }
                }
                Message::Response(_) => {}
            }
        }
        Ok(())
    }

    /// Asks the client to tell the server when `.atamp` and `.pddl` files change on disk.
    fn watch_files(&mut self) -> Result<(), Error> {
        let watchers = ["**/*.atamp", "**/*.pddl"]
            .map(|glob| FileSystemWatcher { glob_pattern: GlobPattern::String(glob.into()), kind: None })
            .to_vec();
        let options = DidChangeWatchedFilesRegistrationOptions { watchers };
        let registration = Registration {
            id: "atamp-watched-files".into(),
            method: DidChangeWatchedFiles::METHOD.into(),
            register_options: Some(serde_json::to_value(options)?),
        };
        let params = RegistrationParams { registrations: vec![registration] };
        let request = Request::new(
            RequestId::from("atamp-register-watchers".to_string()),
            RegisterCapability::METHOD.into(),
            params,
        );
        self.connection.sender.send(Message::Request(request))?;
        Ok(())
    }

    fn request(&mut self, request: Request) -> Response {
        let id = request.id.clone();
        let result = match request.method.as_str() {
            HoverRequest::METHOD => self.with::<HoverRequest>(request, |s, p| {
                let at = p.text_document_position_params;
                s.locate(&at.text_document.uri, at.position)
                    .and_then(|(a, f, o)| crate::hover::hover(a, f, o))
            }),
            GotoDefinition::METHOD => self.with::<GotoDefinition>(request, |s, p| {
                let at = p.text_document_position_params;
                let (a, f, o) = s.locate(&at.text_document.uri, at.position)?;
                Some(lsp_types::GotoDefinitionResponse::Array(crate::navigate::definition(a, f, o)))
            }),
            References::METHOD => self.with::<References>(request, |s, p| {
                let at = p.text_document_position;
                let (a, f, o) = s.locate(&at.text_document.uri, at.position)?;
                Some(crate::navigate::references(a, f, o, p.context.include_declaration))
            }),
            PrepareRenameRequest::METHOD => self.with::<PrepareRenameRequest>(request, |s, p| {
                let (a, f, o) = s.locate(&p.text_document.uri, p.position)?;
                crate::navigate::prepare_rename(a, f, o)
            }),
            Rename::METHOD => {
                let parsed = request.extract::<lsp_types::RenameParams>(Rename::METHOD);
                return match parsed {
                    Ok((id, params)) => {
                        let at = params.text_document_position;
                        let outcome = self
                            .locate(&at.text_document.uri, at.position)
                            .ok_or(crate::navigate::RenameError::NotRenamable)
                            .and_then(|(a, f, o)| crate::navigate::rename(a, f, o, &params.new_name));
                        match outcome {
                            Ok(edit) => Response::new_ok(id, edit),
                            Err(error) => {
                                Response::new_err(id, ErrorCode::InvalidParams as i32, rename_message(&error))
                            }
                        }
                    }
                    Err(error) => {
                        Response::new_err(id, ErrorCode::InvalidParams as i32, format!("{error:?}"))
                    }
                };
            }
            Completion::METHOD => self.with::<Completion>(request, |s, p| {
                let at = p.text_document_position;
                let (a, f, o) = s.locate(&at.text_document.uri, at.position)?;
                Some(lsp_types::CompletionResponse::Array(crate::completion::complete(a, f, o)))
            }),
            SignatureHelpRequest::METHOD => self.with::<SignatureHelpRequest>(request, |s, p| {
                let at = p.text_document_position_params;
                let (a, f, o) = s.locate(&at.text_document.uri, at.position)?;
                crate::signature::help(a, f, o)
            }),
            Formatting::METHOD => self.with::<Formatting>(request, |s, p| s.format(&p.text_document.uri)),
            DocumentSymbolRequest::METHOD => self.with::<DocumentSymbolRequest>(request, |s, p| {
                let (a, f, _) = s.locate(&p.text_document.uri, Position::default())?;
                Some(lsp_types::DocumentSymbolResponse::Nested(crate::symbols::outline(&a.files[f])))
            }),
            SemanticTokensFullRequest::METHOD => self.with::<SemanticTokensFullRequest>(request, |s, p| {
                let (a, f, _) = s.locate(&p.text_document.uri, Position::default())?;
                Some(lsp_types::SemanticTokensResult::Tokens(crate::semantic::tokens(a, f)))
            }),
            CodeActionRequest::METHOD => self.with::<CodeActionRequest>(request, |s, p| {
                let uri = p.text_document.uri.clone();
                let (a, f, _) = s.locate(&uri, Position::default())?;
                Some(crate::actions::quick_fixes(a, f, &uri, p.range))
            }),
            _ => Err(Response::new_err(
                id.clone(),
                ErrorCode::MethodNotFound as i32,
                format!("unknown method {}", request.method),
            )),
        };
        result.unwrap_or_else(|response| response)
    }

    /// Runs `handler` on the request's parameters and wraps its answer.
    fn with<R>(
        &mut self,
        request: Request,
        handler: impl FnOnce(&mut Self, R::Params) -> R::Result,
    ) -> Result<Response, Response>
    where
        R: lsp_types::request::Request,
        R::Params: DeserializeOwned,
    {
        match request.extract::<R::Params>(R::METHOD) {
            Ok((id, params)) => Ok(Response::new_ok(id, handler(self, params))),
            Err(error) => Err(Response::new_err(
                RequestId::from(0),
                ErrorCode::InvalidParams as i32,
                format!("{error:?}"),
            )),
        }
    }

    /// The analysis, file and byte offset of a position in a document.
    fn locate(&mut self, uri: &Uri, position: Position) -> Option<(&Analysis, usize, usize)> {
        let path = path_of(uri);
        let analysis = self.workspace.analysis(&path);
        let file = analysis.file(&path)?;
        let source = &analysis.files[file];
        let offset = source.lines.offset(&source.text, position);
        Some((analysis, file, offset))
    }

    fn format(&mut self, uri: &Uri) -> Option<Vec<TextEdit>> {
        let path = path_of(uri);
        let document = self.workspace.documents.get(&path)?;
        let formatted = atamp_lang::fmt::format(&document.text).ok()?;
        if formatted == document.text {
            return Some(Vec::new());
        }
        let lines = LineMap::new(&document.text, self.workspace.encoding);
        let range = lines.range(&document.text, atamp_lang::Span::new(0, document.text.len()));
        Some(vec![TextEdit::new(range, formatted)])
    }

    fn notification(&mut self, notification: Notification) -> Result<(), Error> {
        match notification.method.as_str() {
            DidOpenTextDocument::METHOD => {
                let params: lsp_types::DidOpenTextDocumentParams = parameters(notification)?;
                let document = params.text_document;
                let path = path_of(&document.uri);
                self.uris.insert(path.clone(), document.uri);
                self.workspace
                    .documents
                    .insert(path.clone(), Document { text: document.text, version: document.version });
                self.changed(&path)
            }
            DidChangeTextDocument::METHOD => {
                let params: lsp_types::DidChangeTextDocumentParams = parameters(notification)?;
                let path = path_of(&params.text_document.uri);
                let encoding = self.workspace.encoding;
                if let Some(document) = self.workspace.documents.get_mut(&path) {
                    for change in params.content_changes {
                        apply(document, change, encoding);
                    }
                    document.version = params.text_document.version;
                }
                self.changed(&path)
            }
            DidCloseTextDocument::METHOD => {
                let params: lsp_types::DidCloseTextDocumentParams = parameters(notification)?;
                let path = path_of(&params.text_document.uri);
                self.workspace.documents.remove(&path);
                self.changed(&path)?;
                // Diagnostics of a closed file go with it, as in other servers.
                if let Some(uri) = self.uris.remove(&path) {
                    self.published.remove(&path);
                    self.publish(uri, Vec::new())?;
                }
                Ok(())
            }
            DidChangeWatchedFiles::METHOD => {
                let params: lsp_types::DidChangeWatchedFilesParams = parameters(notification)?;
                let mut reopen = Vec::new();
                for change in params.changes {
                    let path = path_of(&change.uri);
                    // The editor owns an open document: its text, not the disk's, is checked.
                    if !self.workspace.documents.contains_key(&path) {
                        reopen.extend(self.workspace.invalidate(&path));
                    }
                }
                reopen.sort();
                reopen.dedup();
                for path in reopen {
                    self.republish(&path)?;
                }
                Ok(())
            }
            _ => Ok(()),
        }
    }

    /// Re-analyses what `path` concerns and publishes the diagnostics of every unit affected.
    fn changed(&mut self, path: &Path) -> Result<(), Error> {
        for open in self.workspace.invalidate(path) {
            self.republish(&open)?;
        }
        Ok(())
    }

    /// Analyses the unit of the open document `path` and publishes every file's diagnostics.
    fn republish(&mut self, path: &Path) -> Result<(), Error> {
        let analysis = self.workspace.analysis(path);
        let mut outgoing = Vec::new();
        for (index, file) in analysis.files.iter().enumerate() {
            if file.embedded {
                continue;
            }
            let uri = match self.uris.get(&file.path) {
                Some(uri) => uri.clone(),
                None => match crate::uri::from_path(&file.path) {
                    Some(uri) => uri,
                    None => continue,
                },
            };
            let diagnostics = crate::diagnostics::of_file(analysis, index, &uri, self.book.as_deref());
            // Files with nothing to report are published only to clear what they had.
            if diagnostics.is_empty() && !self.published.contains(&file.path) && index >= analysis.roots {
                continue;
            }
            outgoing.push((file.path.clone(), uri, diagnostics));
        }
        for (path, uri, diagnostics) in outgoing {
            if diagnostics.is_empty() {
                self.published.remove(&path);
            } else {
                self.published.insert(path);
            }
            self.publish(uri, diagnostics)?;
        }
        Ok(())
    }

    fn publish(&self, uri: Uri, diagnostics: Vec<lsp_types::Diagnostic>) -> Result<(), Error> {
        let version =
            crate::uri::to_path(&uri).and_then(|p| self.workspace.documents.get(&p)).map(|d| d.version);
        let params = PublishDiagnosticsParams { uri, diagnostics, version };
        let notification = Notification::new(PublishDiagnostics::METHOD.into(), params);
        self.connection.sender.send(Message::Notification(notification))?;
        Ok(())
    }
}

fn rename_message(error: &crate::navigate::RenameError) -> String {
    match error {
        crate::navigate::RenameError::NotRenamable => {
            "nothing here can be renamed: put the cursor on a name this unit declares".into()
        }
        crate::navigate::RenameError::InvalidName(name) => {
            format!("`{name}` is not a name: start with a letter, then letters, digits, `-` or `_`")
        }
    }
}

fn parameters<P: DeserializeOwned>(notification: Notification) -> Result<P, Error> {
    Ok(serde_json::from_value(notification.params)?)
}

/// The path a document's URI names; an `untitled:` or other non-file URI stands for itself.
fn path_of(uri: &Uri) -> PathBuf {
    crate::uri::to_path(uri).unwrap_or_else(|| PathBuf::from(uri.as_str()))
}

/// Applies one change to a document: a range replaced, or the whole text.
fn apply(document: &mut Document, change: TextDocumentContentChangeEvent, encoding: Encoding) {
    match change.range {
        Some(range) => {
            let lines = LineMap::new(&document.text, encoding);
            let span = lines.span(&document.text, range);
            document.text.replace_range(span.start..span.end, &change.text);
        }
        None => document.text = change.text,
    }
}
