# Gimbal Lab: the two commands of the README, and the steps they are made of.
#   make run   installs what is missing, builds, and starts the app
#   make test  installs what is missing, builds, and runs every test (the browser's too)
#   make web   builds the browser's page into build-web/site/; make web-serve serves it
BUILD_DIR ?= build
JOBS ?= $(shell nproc)

# Debian 12 packages (docs/platform.md, Debian packages), by what needs them, so that each
# command installs only its own: `make run` the window's build and run (RUN_PACKAGES);
# `make web` adds Emscripten and fonttools (which cuts the page's font); `make package` the
# man page's and icons' tools; `make test` (make deps) all of these and the tests' own;
# `make sanitize` and `make fuzz` clang-14, its sanitizer and libFuzzer runtimes and lld too.
RUN_PACKAGES := build-essential cmake ninja-build pkg-config libeigen3-dev libimgui-dev libstb-dev \
  libglfw3-dev libosmesa6-dev libegl-dev libgl1-mesa-dri libpng-dev libgif-dev libimagequant-dev \
  python3-glad fonts-dejavu-core nlohmann-json3-dev libtomlplusplus-dev libcli11-dev
WEB_PACKAGES := $(RUN_PACKAGES) emscripten python3-fonttools
PACKAGE_PACKAGES := $(RUN_PACKAGES) help2man librsvg2-bin
# The tests': GoogleTest and Google Benchmark; Xvfb, xauth (only a Recommends of xvfb, but
# xvfb-run needs it), xdotool and libx11-dev for the window under X; python3-scipy, nodejs
# and npm for the peers of tests/peers (three.js itself is npm's, pinned in
# tests/peers/three); python3-pil decodes the GIFs as a peer; chromium and firefox-esr run
# the page's tests (tests/web, driven by puppeteer-core from npm, pinned there);
# desktop-file-utils, appstream and man-db check the install (tests/install).
TEST_PACKAGES := $(sort $(WEB_PACKAGES) $(PACKAGE_PACKAGES) libgtest-dev libbenchmark-dev \
  xvfb xauth xdotool libx11-dev python3-scipy python3-pil chromium firefox-esr \
  desktop-file-utils appstream man-db)
SANITIZE_PACKAGES := clang-14 libclang-rt-14-dev lld
# Debian's nodejs and npm, unless a node with its npm is already there: NodeSource's nodejs
# package brings npm itself and conflicts with Debian's.
NODE_PACKAGES := $(if $(shell command -v node && command -v npm),,nodejs npm)
THREE_DIR := tests/peers/three
WEB_TESTS_DIR := tests/web

.PHONY: deps debian-deps run-deps web-deps package-deps sanitize-deps build test sanitize fuzz soak run bench \
  screenshots animations contact-sheet format clean web web-serve install package print-packages

deps: debian-deps $(THREE_DIR)/node_modules/.package-lock.json $(WEB_TESTS_DIR)/node_modules/.package-lock.json

# install-packages(LIST): apt-get installs those of LIST that are missing (as root), or
# prints the command that would.
define install-packages
	@installed=" $$(dpkg-query -W -f='$${db:Status-Status}:$${Package} ' $(1) 2>/dev/null) "; \
	missing=""; \
	for p in $(1); do \
	  case "$$installed" in *" installed:$$p "*) ;; *) missing="$$missing $$p" ;; esac; \
	done; \
	if [ -z "$$missing" ]; then exit 0; fi; \
	if [ "$$(id -u)" -eq 0 ]; then \
	  echo "make: installing$$missing"; \
	  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $$missing; \
	else \
	  echo "make: missing packages; run:"; \
	  echo "  sudo apt-get install -y --no-install-recommends$$missing"; \
	  exit 1; \
	fi
endef
debian-deps:
	$(call install-packages,$(TEST_PACKAGES) $(NODE_PACKAGES))
run-deps:
	$(call install-packages,$(RUN_PACKAGES))
web-deps:
	$(call install-packages,$(WEB_PACKAGES))
package-deps:
	$(call install-packages,$(PACKAGE_PACKAGES))
sanitize-deps:
	$(call install-packages,$(SANITIZE_PACKAGES))

# The package list of one command (WHAT=run, web, package, test or sanitize), for
# tests/install's check that `make run` installs no test tool.
PACKAGES_OF_run := $(RUN_PACKAGES)
PACKAGES_OF_web := $(WEB_PACKAGES)
PACKAGES_OF_package := $(PACKAGE_PACKAGES)
PACKAGES_OF_test := $(TEST_PACKAGES) $(NODE_PACKAGES)
PACKAGES_OF_sanitize := $(TEST_PACKAGES) $(NODE_PACKAGES) $(SANITIZE_PACKAGES)
print-packages:
	@$(if $(PACKAGES_OF_$(WHAT)),echo $(PACKAGES_OF_$(WHAT)),echo "make print-packages: WHAT=run|web|package|test|sanitize" >&2; exit 2)

# The three.js of package-lock.json, again whenever the lock changes.
$(THREE_DIR)/node_modules/.package-lock.json: $(THREE_DIR)/package-lock.json | debian-deps
	cd $(THREE_DIR) && npm ci --no-audit --no-fund

# puppeteer-core only drives Debian's chromium: it downloads no browser of its own.
$(WEB_TESTS_DIR)/node_modules/.package-lock.json: $(WEB_TESTS_DIR)/package-lock.json | debian-deps
	cd $(WEB_TESTS_DIR) && npm ci --no-audit --no-fund

# A first configure is without the tests (what `make run` needs); `make build` turns them on
# (GoogleTest and the test tools are then needed, which deps installs).
$(BUILD_DIR)/CMakeCache.txt:
	cmake -S . -B $(BUILD_DIR) -G Ninja -DCMAKE_BUILD_TYPE=Release -DBUILD_TESTING=OFF

build: deps $(BUILD_DIR)/CMakeCache.txt
	@grep -q '^BUILD_TESTING:BOOL=ON' $(BUILD_DIR)/CMakeCache.txt || cmake -S . -B $(BUILD_DIR) -DBUILD_TESTING=ON
	cmake --build $(BUILD_DIR) -j$(JOBS)

test: deps build web
	cd $(BUILD_DIR) && ctest --output-on-failure -j$(JOBS) --output-junit ctest-junit.xml

# The browser's page, built by Debian's Emscripten from the same sources (docs/web.md):
# everything lands in build-web/site/, which any static file server can host. Emscripten's
# optimiser needs Debian's node-acorn, which is found through NODE_PATH.
WEB_DIR ?= build-web
WEB_PORT ?= 8080
EMSCRIPTEN_ENV := NODE_PATH=/usr/share/nodejs
web: web-deps
	app/web/fetch_imgui_source.sh $(WEB_DIR)
	app/web/fetch_encoder_sources.sh $(WEB_DIR)
	@test -f $(WEB_DIR)/CMakeCache.txt || $(EMSCRIPTEN_ENV) emcmake cmake -S . -B $(WEB_DIR) -G Ninja \
	  -DCMAKE_BUILD_TYPE=Release -DIMGUI_SOURCE_DIR=$(CURDIR)/$(WEB_DIR)/imgui-1.86 \
	  -DENCODER_SOURCE_DIR=$(CURDIR)/$(WEB_DIR)
	$(EMSCRIPTEN_ENV) cmake --build $(WEB_DIR) -j$(JOBS)
	@echo "make web: the site is in $(WEB_DIR)/site/ (make web-serve serves it); the one-file page is $(WEB_DIR)/gimbal-lab.html"

web-serve: web
	@echo "make web-serve: open http://127.0.0.1:$(WEB_PORT)/ (Ctrl+C stops)"
	cd $(WEB_DIR)/site && python3 -m http.server --bind 127.0.0.1 $(WEB_PORT)

# One clang-14 build with AddressSanitizer and UndefinedBehaviorSanitizer (GIMBAL_SANITIZE in
# CMakeLists.txt) serves both `make sanitize` and `make fuzz`, in its own build directory. It
# is built at -O1 with line tables only: the reports' stack traces keep their files and
# lines, at a fraction of full debug information's compile and link time. It builds no
# benchmark and no test that only runs on X11.
ASAN_DIR ?= build-asan
ASAN_OPT := -O1 -gline-tables-only -DNDEBUG
$(ASAN_DIR)/CMakeCache.txt:
	CC=clang-14 CXX=clang++-14 cmake -S . -B $(ASAN_DIR) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$(ASAN_OPT)" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$(ASAN_OPT)" \
	  -DGIMBAL_SANITIZE=ON -DGIMBAL_BENCHMARKS=OFF

# The test suite, sanitized. Any report fails the test that caused it (halt_on_error; UBSan
# does not recover). tests/sanitize/lsan.supp names the one leak that is Mesa's, not ours.
# The x11 tests (the window driven by xdotool) do not run here: their waits are made for a
# release build, and Mesa's GLX modules, unloaded by glfwTerminate, show as leaks from
# "<unknown module>" (tests/sanitize/keep_modules.c). Instead the sanitized window renders
# frames and a screenshot under Xvfb with those modules kept mapped.
# The web tests do not run here either: they test the page Emscripten built, not this build.
# LeakSanitizer does not scan thread-local storage (use_tls=0): its tracer crashed reading
# that of Mesa's threads at a snapshot's exit, every time for one output path (an LSan bug,
# google/sanitizers#1353). Nothing of ours lives only there. A test that still fails only
# because the tracer crashed runs once more (tests/sanitize/retry_tracer_crashes.py);
# nothing else does.
SANITIZE_ENV := ASAN_OPTIONS=halt_on_error=1:detect_leaks=1:detect_stack_use_after_return=1:strict_string_checks=1 \
  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0:use_tls=0 \
  UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1
sanitize: deps sanitize-deps $(ASAN_DIR)/CMakeCache.txt
	cmake --build $(ASAN_DIR) -j$(JOBS)
	cd $(ASAN_DIR) && $(SANITIZE_ENV) $(CURDIR)/tests/sanitize/retry_tracer_crashes.py \
	  --output-on-failure -j$(JOBS) -LE "x11|web" --output-junit ctest-junit.xml
	cc -shared -fPIC -o $(ASAN_DIR)/keep_modules.so tests/sanitize/keep_modules.c
	cd $(ASAN_DIR) && rm -rf window-smoke && mkdir window-smoke && \
	  $(SANITIZE_ENV) XDG_CONFIG_HOME=$$PWD/window-smoke xvfb-run -a -s "-screen 0 1280x720x24" \
	  env LD_PRELOAD=$$PWD/keep_modules.so ASAN_OPTIONS=halt_on_error=1:detect_leaks=1 \
	  ./gimbal-lab window --preset gimbal-zyx-lock --width 640 --height 360 --frames 5 \
	  --screenshot window-smoke/window.png

# The libFuzzer targets of tests/fuzz (linked with -fsanitize=fuzzer against the sanitized
# libraries above), each run for FUZZ_SECONDS on its seed corpus, as many at a time as there
# are cores (tests/fuzz/run_fuzzers.sh says which seeds each starts from, and where a
# finding is written).
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := convert commands state labs lessons layout core
fuzz: deps sanitize-deps $(ASAN_DIR)/CMakeCache.txt
	cmake --build $(ASAN_DIR) -j$(JOBS) --target fuzzers
	tests/fuzz/run_fuzzers.sh $(ASAN_DIR) $(FUZZ_SECONDS) $(JOBS) $(FUZZ_TARGETS)

# The window when there is a display. Without one, the gunner presets rendered headlessly
# through `snapshot`, so `make run` still shows something and succeeds.
GL := ./$(BUILD_DIR)/gimbal-lab
RUN_SNAPSHOTS := $(BUILD_DIR)/run-snapshots
run: run-deps $(BUILD_DIR)/CMakeCache.txt
	cmake --build $(BUILD_DIR) -j$(JOBS) --target gimbal-lab
	@if [ -n "$$DISPLAY$$WAYLAND_DISPLAY" ]; then \
	  $(GL) window; \
	else \
	  echo "make run: no display (DISPLAY/WAYLAND_DISPLAY unset); rendering the gunner presets instead"; \
	  mkdir -p $(RUN_SNAPSHOTS) && \
	  for p in $$($(GL) snapshot --list-presets | grep '^gunner-'); do \
	    $(GL) snapshot --preset $$p -o $(RUN_SNAPSHOTS)/$$p.png || exit 1; \
	  done; \
	  echo "make run: the snapshots are in $$(cd $(RUN_SNAPSHOTS) && pwd)/"; \
	fi

# Installs the window and its files under PREFIX (README, Install), or builds the .deb
# (build/gimbal-lab_VERSION_ARCH.deb, CPack). The configure again finds help2man and
# rsvg-convert when the build was configured before package-deps installed them.
PREFIX ?= /usr/local
install: package-deps $(BUILD_DIR)/CMakeCache.txt
	cmake -S . -B $(BUILD_DIR) > /dev/null
	cmake --build $(BUILD_DIR) -j$(JOBS) --target gimbal-lab install-files
	cmake --install $(BUILD_DIR) --prefix $(PREFIX)

package: package-deps $(BUILD_DIR)/CMakeCache.txt
	cmake -S . -B $(BUILD_DIR) > /dev/null
	cmake --build $(BUILD_DIR) -j$(JOBS) --target gimbal-lab install-files
	cd $(BUILD_DIR) && cpack

# Regenerates the golden images on purpose (the tests never do). Look at each one before
# committing it.
screenshots: deps build
	@for p in $$($(GL) snapshot --list-presets); do \
	  $(GL) snapshot --preset $$p --width 1280 --height 720 -o screenshots/$$p.png || exit 1; \
	done

# Ten minutes of the window under Xvfb driven by xdotool, sampling its RSS, then the peak
# RSS of 10-, 100- and 1000-frame sweeps (README, Soak). SOAK_SECONDS=60 for a short one.
soak: deps build
	tests/soak/soak.sh $(GL)

bench: deps build
	./$(BUILD_DIR)/tests/bench/gimbal-bench
	./$(BUILD_DIR)/tests/bench/gimbal-snapshot-bench
	tests/bench/gif_bench.sh $(GL)

# Every preset at each classroom size and font scale, tiled one PNG a size, to look at
# (tools/contact_sheet.py).
contact-sheet: deps build
	tools/contact_sheet.py $(GL) $(BUILD_DIR)/contact-sheets

# The README's animations: sweeps of the states in assets/animations/ as GIFs in
# screenshots/ (open each before committing it).
ANIMATION = $(GL) snapshot --width 640 --height 360
animations: deps build
	$(ANIMATION) --state assets/animations/gunner-sweep.json --sweep elevation:0:90:2 --bounce \
	  -o screenshots/gunner-sweep.gif
	$(ANIMATION) --state assets/animations/gimbal-lock.json --sweep beta:0:90:2 --bounce \
	  -o screenshots/gimbal-lock.gif
	$(ANIMATION) --state assets/animations/control-unwinding.json --sweep time:0:30:0.25 \
	  -o screenshots/control-unwinding.gif

format:
	clang-format -i $$(git ls-files '*.cpp' '*.hpp')

clean:
	rm -rf $(BUILD_DIR) $(ASAN_DIR) $(WEB_DIR)
