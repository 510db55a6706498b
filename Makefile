# fixedgl for C users: build, test, report, install.
#   make                    release build: target/release/libfixedgl.so
#   make test               every test (installs OSMesa for the comparisons when missing)
#   make report             renders the scene corpus on fixedgl and OSMesa, and the shading study: report/
#   make bench              times fixedgl against llvmpipe (about 10 minutes): docs/bench.md
#   make headers            regenerates include/GL/*.h from the Rust sources
#   make install PREFIX=DIR library (also as libOSMesa), headers and pkg-config files under DIR
#   make sanitize           C API tests and a few scenes under valgrind memcheck and ASan+UBSan

PREFIX ?= /usr/local
CARGO ?= cargo
LIBNAME = libfixedgl.so
SONAME = $(LIBNAME).0
VERSION = 0.1.0

.PHONY: all test report bench headers install deps clean sanitize

all:
	$(CARGO) build --release

# The differential tests compare with Mesa's OSMesa and compile C against Mesa's headers; the
# drop-in programs (tests/programs.rs) also need pkg-config, Mesa's libGLU and PyOpenGL.
DEPS_PKGS = libosmesa6-dev mesa-common-dev gcc pkg-config libglu1-mesa-dev python3-opengl
deps:
	@if [ -f /usr/include/GL/osmesa.h ] && [ -f /usr/include/GL/gl.h ] && [ -f /usr/include/GL/glext.h ] \
	    && ls /usr/lib/*/libOSMesa.so >/dev/null 2>&1 && command -v cc >/dev/null \
	    && command -v pkg-config >/dev/null && [ -f /usr/include/GL/glu.h ] \
	    && [ -d /usr/lib/python3/dist-packages/OpenGL ]; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing $(DEPS_PKGS)"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(DEPS_PKGS); \
	else \
	    echo "OSMesa, Mesa's GL headers, GLU and PyOpenGL are needed; run as root:"; \
	    echo "    apt-get install -y $(DEPS_PKGS)"; \
	    exit 1; \
	fi

test: deps
	$(CARGO) build --release
	$(CARGO) test --release

# Also refreshes docs/ (summary and plot) and the summary block of README.md.
report: deps all
	$(CARGO) run --release --bin fixedgl-report -- --out report --publish docs --readme README.md
	$(CARGO) run --release --bin fixedgl-report -- shading --out report --publish docs --readme README.md

# Timing, not a test (make test only smoke-tests it): every corpus scene plus the programs of
# c_tests/bench/bench.c on fixedgl, llvmpipe with its default threads and with
# LP_NUM_THREADS=0, interleaved over rounds. Writes target/bench/ and publishes docs/bench.md,
# docs/bench*.tsv and docs/bench_scaling.png. Options go in BENCH_ARGS, e.g.
#   make bench BENCH_ARGS="--parts corpus --scenes light_sphere_64x32_512 --rounds 3"
# (fixedgl-report --bench --help lists them).
BENCH_ARGS ?=
bench: deps all
	$(CARGO) run --release --bin fixedgl-report -- --bench --out target/bench --publish docs $(BENCH_ARGS)

headers:
	FIXEDGL_UPDATE_HEADERS=1 $(CARGO) build --release

# The library under its own names and under OSMesa's (so that -lOSMesa, pkg-config osmesa and
# dlopen("libOSMesa.so.8") find it), the headers and two pkg-config files. LIBFILE lets a test
# install the library it has just built.
LIBFILE ?= target/release/$(LIBNAME)
LIBDIR = $(DESTDIR)$(PREFIX)/lib
PC_PREFIX = $(abspath $(PREFIX))
define pc_file
prefix=$(PC_PREFIX)
libdir=$${prefix}/lib
includedir=$${prefix}/include

Name: $(1)
Description: $(2)
Version: $(3)
Libs: -L$${libdir} -l$(4)
Cflags: -I$${includedir}
endef
export FIXEDGL_PC = $(call pc_file,fixedgl,OpenGL 1.x fixed-function pipeline and OSMesa in Rust (fixedgl),$(VERSION),fixedgl)
export OSMESA_PC = $(call pc_file,osmesa,Off-screen rendering library (fixedgl's drop-in for Mesa's OSMesa),8.0.0,OSMesa)
install: all
	install -d $(LIBDIR)/pkgconfig $(DESTDIR)$(PREFIX)/include/GL
	install -m 755 $(LIBFILE) $(LIBDIR)/$(LIBNAME).$(VERSION)
	ln -sf $(LIBNAME).$(VERSION) $(LIBDIR)/$(SONAME)
	ln -sf $(LIBNAME).$(VERSION) $(LIBDIR)/$(LIBNAME)
	ln -sf $(LIBNAME).$(VERSION) $(LIBDIR)/libOSMesa.so.8
	ln -sf libOSMesa.so.8 $(LIBDIR)/libOSMesa.so
	install -m 644 include/GL/gl.h include/GL/osmesa.h $(DESTDIR)$(PREFIX)/include/GL/
	printf '%s\n' "$$FIXEDGL_PC" > $(LIBDIR)/pkgconfig/fixedgl.pc
	printf '%s\n' "$$OSMESA_PC" > $(LIBDIR)/pkgconfig/osmesa.pc

clean:
	$(CARGO) clean
	rm -rf report

# The C API tests and a few scenes under valgrind memcheck (any error or definite/indirect
# leak fails) and, for the C side, AddressSanitizer + UndefinedBehaviorSanitizer (the Rust
# library itself is not instrumented).
SAN_DIR = target/sanitize
SAN_SCENES = extreme_light_distance extreme_normals extreme_geometry extreme_colors prim_triangles_smooth
SAN_CFLAGS = -std=c99 -O1 -g -Wall -Wextra -Werror -Iinclude -Ltarget/release -lfixedgl \
	-Wl,-rpath,$(CURDIR)/target/release -lm -lpthread
VALGRIND = valgrind -q --error-exitcode=99 --leak-check=full --errors-for-leak-kinds=definite,indirect \
	--show-leak-kinds=definite,indirect
sanitize: deps all
	@command -v valgrind >/dev/null || { echo "valgrind is needed: apt-get install -y valgrind"; exit 1; }
	@mkdir -p $(SAN_DIR)
	@set -e; for src in c_tests/api/*.c; do n=$$(basename $$src .c); \
	    cc $$src -o $(SAN_DIR)/$$n $(SAN_CFLAGS); \
	    echo "valgrind api/$$n"; $(VALGRIND) $(SAN_DIR)/$$n; \
	    cc -fsanitize=address,undefined -fno-sanitize-recover=all $$src -o $(SAN_DIR)/$$n.asan $(SAN_CFLAGS); \
	    echo "asan+ubsan api/$$n"; ASAN_OPTIONS=detect_leaks=1 $(SAN_DIR)/$$n.asan; done
	@set -e; for n in $(SAN_SCENES); do \
	    cc c_tests/scenes/$$n.c -o $(SAN_DIR)/$$n $(SAN_CFLAGS); \
	    echo "valgrind scenes/$$n"; $(VALGRIND) $(SAN_DIR)/$$n --out $(SAN_DIR)/$$n.pam >/dev/null; \
	    cc -fsanitize=address,undefined -fno-sanitize-recover=all c_tests/scenes/$$n.c -o $(SAN_DIR)/$$n.asan $(SAN_CFLAGS); \
	    echo "asan+ubsan scenes/$$n"; $(SAN_DIR)/$$n.asan >/dev/null; done
	@echo "sanitize: all clean"
