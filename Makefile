# The two commands of the README: `make demo` runs the main job, `make test` runs the tests.
# Everything the tests need is installed here: mdbook under .tools/ from crates.io, and the
# PyTorch that tch links (runtime/learn) in .venv/ from PyPI, by scripts/setup-torch.sh.

MDBOOK_VERSION := 0.5.4
TOOLS := $(CURDIR)/.tools
MDBOOK := $(TOOLS)/bin/mdbook
ATAMP := target/release/atamp

.PHONY: demo test build torch fixtures book bench fuzz

## Build atamp, check every shipped domain and sample file, ground them, and plan a sample twice:
## with the default lama-first (fast, unit costs) and optimally with A* on LM-cut.
demo: build
	$(ATAMP) check domains stdlib tests/fixtures
	$(ATAMP) check --stats tests/fixtures/pddl
	$(ATAMP) plan tests/fixtures/pddl/delivery/domain.pddl tests/fixtures/pddl/delivery/p01.pddl
	$(ATAMP) plan tests/fixtures/pddl/delivery/domain.pddl tests/fixtures/pddl/delivery/p01.pddl \
	  --search "astar(lmcut())"

build: torch
	cargo build --release --locked

## Install PyTorch 2.13.0 into .venv (once; later runs only check it) for tch to link.
torch:
	bash scripts/setup-torch.sh

## Rewrite runtime/learn's PyTorch Geometric fixture (needs torch-geometric, installed here).
fixtures:
	bash scripts/setup-torch.sh --fixtures
	.venv/bin/python runtime/learn/fixtures/make_transformer_conv_fixture.py

## Build everything, run every test, lint, and build the book (a broken book fails).
test: build $(MDBOOK)
	cargo test --workspace --locked
	cargo clippy --workspace --locked --lib --bins -- -D warnings
	$(ATAMP) fmt --check domains stdlib tests/fixtures/pddl
	$(MDBOOK) build book

book: $(MDBOOK)
	$(MDBOOK) build book

bench:
	cargo bench --locked --bench parse_corpus

## Fuzz the parser for ten minutes (needs cargo-fuzz; nightly flags via RUSTC_BOOTSTRAP).
fuzz:
	cd fuzz && RUSTC_BOOTSTRAP=1 cargo fuzz run parse -- -max_total_time=600

$(MDBOOK):
	cargo install mdbook --version $(MDBOOK_VERSION) --locked --root $(TOOLS)
