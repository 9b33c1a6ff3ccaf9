# The two commands of the README: `make demo` runs the main job, `make test` runs the tests.
# Everything the tests need is installed here: mdbook under .tools/ from crates.io, the
# PyTorch that tch links (runtime/learn) in .venv/ from PyPI, by scripts/setup-torch.sh, and the
# 3-D viewer's npm packages under viewer/ (Chromium, for its test, by scripts/install-viewer.sh).

MDBOOK_VERSION := 0.5.4
TOOLS := $(CURDIR)/.tools
MDBOOK := $(TOOLS)/bin/mdbook
ATAMP := target/release/atamp
# The Fetch demonstration's two tasks on its scene, seed 7, 200 candidates a task (the paper's).
FETCH_DEMO := $(ATAMP) run domains/fetch --scene domains/fetch/demo.atamp --task "(load (red blue))" \
  --task "(unload (red))" --seed 7 --candidates 200

.PHONY: demo fetch-demo-myopic fetch-demo-antamp test build torch viewer chromium robot-peers robot-bench viewer-screenshot fetch-results fixtures book bench fuzz fuzz-ci namo-validation estimator-peer fetch-model \
  editors-test vscode-test vscode-package slurm-test

## Build atamp, check every shipped domain, plan a classical sample with lama-first, then run
## refinement TAMP on NAMO: one blocked task (drawn as namo-wall.svg) and a 20-task sequence in
## a random room, each task the best of 100 candidate plans (the paper's Myopic planner); then
## the paper's evaluation in small (datagen, train, the four planners), afresh: domains/namo/quick/;
## then three cabinet tasks in 3-D with Fetch, drawn from above as cabinet.svg; then the Fetch
## demonstration's two tasks at 200 candidates a task, Myopic and with the committed estimator
## (AntTAMP) side by side, timed as ROS trajectories in fetch-demo.json and fetch-demo-antamp.json
## and played in 3-D by the pages fetch-demo.html and fetch-demo-antamp.html.
demo: build
	$(ATAMP) check domains stdlib tests/fixtures
	$(ATAMP) plan tests/fixtures/pddl/delivery/domain.pddl tests/fixtures/pddl/delivery/p01.pddl
	$(ATAMP) run domains/namo --task "(reach b10)" --scene domains/namo/wall.atamp --seed 5 \
	  --candidates 100 --render namo-wall.svg
	$(ATAMP) run domains/namo --sequence 20 --candidates 100 --scene-seed 1 --seed 2
	rm -rf domains/namo/quick
	$(ATAMP) eval domains/namo/experiment.ron --quick
	$(ATAMP) run domains/cabinet --sequence 3 --scene-seed 3 --seed 1 --candidates 5 --render cabinet.svg
	$(MAKE) --no-print-directory -j2 --output-sync=target fetch-demo-myopic fetch-demo-antamp
	@echo "The Fetch demonstration plays in 3-D in $(CURDIR)/fetch-demo.html (Myopic) and"
	@echo "$(CURDIR)/fetch-demo-antamp.html (AntTAMP): open them in a browser."

# The Fetch demonstration's two planners, run side by side by `make demo` (each run is one
# thread), each printing its plans whole.
fetch-demo-myopic:
	$(FETCH_DEMO) --trajectory fetch-demo.json --render fetch-demo.html

fetch-demo-antamp:
	$(FETCH_DEMO) --trajectory fetch-demo-antamp.json --render fetch-demo-antamp.html \
	  --anticipatory domains/fetch/results/model.safetensors

## Build `atamp` and `atamp-train` (its own package, the one that links libtorch), which
## `atamp train` and `atamp eval` run from beside `atamp`; `atamp` inlines the viewer's bundle.
build: torch viewer
	cargo build --release --locked -p atamp -p atamp-train

## The 3-D viewer's bundle, viewer/dist/viewer.js: three.js and urdf-loader from npm (pinned by
## viewer/package-lock.json) bundled by esbuild with the machine's Node. `atamp` inlines it into
## the pages `atamp run --render FILE.html` writes; built, never committed.
viewer:
	cd viewer && npm ci --no-audit --no-fund && npm run build

## Take the book's picture of the viewer (book/src/tutorial/fetch-viewer.png) with the viewer's
## test, in headless Chromium.
viewer-screenshot: build
	ATAMP_VIEWER_SCREENSHOT=book/src/tutorial/fetch-viewer.png \
	  cargo test --release --locked -p atamp --test viewer

## Install PyTorch 2.13.0 into .venv (once; later runs only check it) for tch to link.
torch:
	bash scripts/setup-torch.sh

## Rewrite runtime/learn's PyTorch Geometric fixture (needs torch-geometric, installed here).
fixtures:
	bash scripts/setup-torch.sh --fixtures
	.venv/bin/python runtime/learn/fixtures/make_transformer_conv_fixture.py

## The estimator's peer: the dataset featurised and split as `atamp train` splits it (JSON under
## target/), the same architecture trained on it with PyTorch Geometric, and its held-out MAE and
## pairwise order accuracy written beside the model, for `atamp eval`'s report (rewrite that with
## `atamp eval domains/namo/experiment.ron --report-only`). The defaults are the full pipeline's
## dataset, epochs and seed; the model there must have been trained with the same two.
PEER_DATA ?= domains/namo/results/data
PEER_EPOCHS ?= 10
PEER_SEED ?= 0
PEER_OUT ?= domains/namo/results/estimator-peer.json
PEER_GRAPHS := target/estimator-peer-graphs.json
estimator-peer: build
	bash scripts/setup-torch.sh --fixtures
	mkdir -p $(dir $(PEER_GRAPHS))
	$(ATAMP) train $(PEER_DATA) --domain domains/namo --epochs $(PEER_EPOCHS) --seed $(PEER_SEED) \
	  --export-graphs $(PEER_GRAPHS)
	.venv/bin/python bench/estimator/pyg_peer.py $(PEER_GRAPHS) --out $(PEER_OUT) --seed $(PEER_SEED) \
	  --command "make estimator-peer PEER_DATA=$(PEER_DATA) PEER_EPOCHS=$(PEER_EPOCHS) PEER_SEED=$(PEER_SEED)"

## Build everything, run every test (the VS Code extension's too), lint, and build the book (a
## broken book fails); then check that the book's highlighter colours its atamp snippets with the
## highlight.js that mdBook ships.
test: build $(MDBOOK) vscode-test chromium robot-peers
	cargo test --workspace --locked
	cargo clippy --workspace --locked --lib --bins -- -D warnings
	$(ATAMP) fmt --check domains stdlib tests/fixtures/pddl
	$(MDBOOK) build book
	node --test book/highlight-atamp.test.js

## Debian's Chromium, for the viewer's test (needs root and apt-get where it is missing).
chromium:
	bash scripts/install-viewer.sh

## Pinocchio, coal, TRAC-IK and PyBullet in .venv, for the robot bench's agreement test.
robot-peers: torch
	bash scripts/install-robot-peers.sh

## The robot peer bench (book/src/bench/robot.md): atamp and the rrt crate, then the Python peers
## on the same problems. About 10 minutes on the 2-core machine.
robot-bench: robot-peers
	cargo bench -p atamp-robot-bench --bench robot_peer
	.venv/bin/python bench/robot/peer.py

book: $(MDBOOK)
	$(MDBOOK) build book

## Run Neovim and Emacs headless with the setups under editors/ and check that each shows the
## diagnostic `atamp lsp` publishes for a broken domain; Helix's languages.toml is checked as
## TOML. Needs nvim, emacs and Eglot: `bash scripts/install-editors.sh` installs them on Debian.
editors-test: build
	ATAMP=$(ATAMP) bash scripts/editors-test.sh

## Bring up a one-node Slurm cluster here (munged, slurmctld, slurmd in a temporary folder), run
## the quick NAMO pipeline through it with scripts/slurm/submit.sh in two shards, and check that
## it writes the bytes of one `atamp eval` (stage wall times aside). Needs root: it installs
## Debian's slurm-wlm and munge when they are missing. About 2 minutes on 2 cores.
slurm-test: build
	ATAMP=$(ATAMP) bash scripts/slurm/test.sh

## The VS Code extension's tests (editors/vscode): its grammar's assertion files, the grammar
## over every shipped file, book snippet and IPC file, and the client. npm installs the pinned
## tools from the lockfile first, so a fresh machine needs only Node and npm.
vscode-test:
	cd editors/vscode && npm ci --no-audit --no-fund && npm test

## Package the VS Code extension as editors/vscode/atamp-VERSION.vsix, for
## `code --install-extension`. There is no public repository to name in its manifest yet.
vscode-package:
	cd editors/vscode && npm ci --no-audit --no-fund && npm run package

bench:
	cargo bench --locked -p atamp-lang --bench parse_corpus
	cargo bench --locked -p atamp-compiler --bench check_large
	cargo bench --locked -p atamp-compiler --bench ground_corpus
	cargo bench --locked --bench startup

## Choose NAMO's featurisation on validation scenes (datagen seed 1, disjoint from the
## reproduction's): trains each variant and writes domains/namo/results/validation.md, which
## `atamp eval` includes in RESULTS.md. About 8 minutes on 2 cores.
namo-validation: build
	python3 bench/estimator/namo_validation.py

## The Fetch demonstration's estimator: 600 random scenes of the demo's composition (six
## cylinders, two of each colour), each labelled with all 14 tasks at 4 candidates, then 40 epochs
## of training into domains/fetch/results/model.safetensors, which `atamp run … --anticipatory`
## reads. The labels stay in domains/fetch/results/data (not committed); a killed run resumes.
fetch-model: build
	$(ATAMP) datagen domains/fetch --states 600 --candidates 4 --retries 2 --seed 0 \
	  --out domains/fetch/results/data
	$(ATAMP) train domains/fetch/results/data --domain domains/fetch --epochs 40 --seed 0 \
	  --out domains/fetch/results/model.safetensors

## The Fetch demonstration's results: both planners on the demo at 200 candidates a task, their
## trajectories, viewer pages and top views in domains/fetch/results/, and
## domains/fetch/RESULTS.md. About a minute.
fetch-results: build
	python3 bench/fetch/results.py

## Fuzz every target under fuzz/fuzz_targets/ for FUZZ_SECONDS each (default half an hour),
## from corpora fuzz/seed.sh seeds; installs cargo-fuzz 0.13.2 if missing (nightly flags via
## RUSTC_BOOTSTRAP). `make fuzz-ci` is the same for 30 s a target.
FUZZ_SECONDS ?= 1800
fuzz:
	FUZZ_SECONDS=$(FUZZ_SECONDS) bash scripts/fuzz-ci.sh

fuzz-ci:
	FUZZ_SECONDS=30 bash scripts/fuzz-ci.sh

$(MDBOOK):
	cargo install mdbook --version $(MDBOOK_VERSION) --locked --root $(TOOLS)
