# FinLab: `make run` starts the app on the simulated rig, `make test` runs the whole suite.
# Both install the Debian packages the project needs first (as root, or through sudo).

BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?=

DEB_PACKAGES := build-essential cmake ninja-build pkg-config \
  qt6-base-dev qt6-charts-dev qt6-serialport-dev qt6-svg-dev qt6-tools-dev qt6-tools-dev-tools \
  qt6-l10n-tools qt6-translations-l10n libqt6opengl6-dev libgl-dev libeigen3-dev libmodbus-dev \
  gcc-avr avr-libc binutils-avr simavr libsimavr-dev libelf-dev \
  clang libclang-rt-14-dev xvfb xauth imagemagick \
  ghostscript

SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)

.PHONY: deps configure build run test test-sanitize bench clean

deps:
	@missing=$$(for p in $(DEB_PACKAGES); do dpkg-query -W -f='$${Status}\n' $$p 2>/dev/null | grep -q 'install ok installed' || echo $$p; done); \
	if [ -n "$$missing" ]; then \
	  echo "Installing Debian packages:" $$missing; \
	  $(SUDO) apt-get update -qq && DEBIAN_FRONTEND=noninteractive $(SUDO) apt-get install -y -qq --no-install-recommends $$missing; \
	fi

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

run: build
	@if [ -z "$$DISPLAY" ] && [ -z "$$WAYLAND_DISPLAY" ] && [ "$$QT_QPA_PLATFORM" != offscreen ]; then \
	  echo "No display here (DISPLAY and WAYLAND_DISPLAY are unset): the GUI cannot open."; \
	  echo "The headless equivalent, on the simulated rig:"; \
	  echo "  $(BUILD)/bin/finlab record --rig sim --a 60 --b 0 --f 1.4 --duration 20 --out $(BUILD)/record.csv"; \
	  rm -f $(BUILD)/record.csv; \
	  $(BUILD)/bin/finlab record --rig sim --a 60 --b 0 --f 1.4 --duration 20 --out $(BUILD)/record.csv; \
	  echo "See $(BUILD)/bin/finlab --help for every command."; \
	else \
	  $(BUILD)/bin/finlab; \
	fi

# The suite, then the same suite built with AddressSanitizer and UndefinedBehaviorSanitizer.
test: build
	cd $(BUILD) && QT_QPA_PLATFORM=offscreen ctest --output-on-failure -j $(JOBS)
	$(MAKE) --no-print-directory test-sanitize

test-sanitize: deps
	cmake -S . -B $(BUILD)-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DFINLAB_SANITIZE=address,undefined \
	  -DFINLAB_BUILD_BENCH=OFF $(CMAKE_FLAGS)
	cmake --build $(BUILD)-asan -j $(JOBS)
	cd $(BUILD)-asan && QT_QPA_PLATFORM=offscreen ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp \
	  ctest --output-on-failure -j $(JOBS)

bench: deps
	cmake -S . -B $(BUILD)-release -G Ninja -DCMAKE_BUILD_TYPE=Release -DFINLAB_BUILD_TESTS=OFF $(CMAKE_FLAGS)
	cmake --build $(BUILD)-release -j $(JOBS) --target finlab-bench
	$(BUILD)-release/bin/finlab-bench --json $(BUILD)-release/bench.json

clean:
	rm -rf $(BUILD) $(BUILD)-release $(BUILD)-asan
