# fixedgl for C users: build, test, report, install.
#   make                    release build: target/release/libfixedgl.so
#   make test               every test (installs OSMesa for the comparisons when missing)
#   make report             renders the scene corpus on fixedgl and OSMesa: report/
#   make headers            regenerates include/GL/*.h from the Rust sources
#   make install PREFIX=DIR library and headers under DIR

PREFIX ?= /usr/local
CARGO ?= cargo
LIBNAME = libfixedgl.so
SONAME = $(LIBNAME).0
VERSION = 0.1.0

.PHONY: all test report headers install deps clean

all:
	$(CARGO) build --release

# The differential tests compare with Mesa's OSMesa and compile C against Mesa's headers.
deps:
	@if [ -f /usr/include/GL/osmesa.h ] && [ -f /usr/include/GL/gl.h ] && [ -f /usr/include/GL/glext.h ] \
	    && ls /usr/lib/*/libOSMesa.so >/dev/null 2>&1 && command -v cc >/dev/null; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	    echo "installing libosmesa6-dev mesa-common-dev"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libosmesa6-dev mesa-common-dev gcc; \
	else \
	    echo "OSMesa and Mesa's GL headers are needed; run as root:"; \
	    echo "    apt-get install -y libosmesa6-dev mesa-common-dev gcc"; \
	    exit 1; \
	fi

test: deps
	$(CARGO) build --release
	$(CARGO) test --release

# Also refreshes docs/ (summary and plot) and the summary block of README.md.
report: deps all
	$(CARGO) run --release --bin fixedgl-report -- --out report --publish docs --readme README.md

headers:
	FIXEDGL_UPDATE_HEADERS=1 $(CARGO) build --release

install: all
	install -d $(DESTDIR)$(PREFIX)/lib $(DESTDIR)$(PREFIX)/include/GL
	install -m 755 target/release/$(LIBNAME) $(DESTDIR)$(PREFIX)/lib/$(LIBNAME).$(VERSION)
	ln -sf $(LIBNAME).$(VERSION) $(DESTDIR)$(PREFIX)/lib/$(SONAME)
	ln -sf $(LIBNAME).$(VERSION) $(DESTDIR)$(PREFIX)/lib/$(LIBNAME)
	install -m 644 include/GL/gl.h include/GL/osmesa.h $(DESTDIR)$(PREFIX)/include/GL/

clean:
	$(CARGO) clean
	rm -rf report
