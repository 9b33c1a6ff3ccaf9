//! The library of the `atamp` executables: the subcommands of `atamp` and what `atamp-train`
//! shares with them (compiling a domain, showing diagnostics, the one command error). It links
//! no libtorch; only the `atamp-train` executable does.

pub mod cli;
