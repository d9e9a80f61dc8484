#!/usr/bin/env bash
# Installs minigl's C library under a prefix:
#
#   crates/capi/install.sh [PREFIX]        (default /usr/local)
#
# builds it (cargo build --release -p minigl-capi) and puts
#   PREFIX/lib/libminigl_c.so, libminigl_c.a     the library (SONAME libminigl_c.so)
#   PREFIX/lib/libOSMesa.so, libOSMesa.so.8      the same library under OSMesa's names,
#                                                for programs and PyOpenGL that open it by name
#   PREFIX/include/GL/{gl,glu,glut,osmesa}.h     the headers
#   PREFIX/lib/pkgconfig/minigl.pc               so `pkg-config --cflags --libs minigl` works
# A program then builds with `cc prog.c $(pkg-config --cflags --libs minigl)`.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
prefix="${1:-/usr/local}"
cd "$root"
cargo build --release -p minigl-capi
target="${CARGO_TARGET_DIR:-$root/target}/release"
version="$(sed -n 's/^version = "\(.*\)"/\1/p' "$here/Cargo.toml" | head -1)"
install -d "$prefix/lib/pkgconfig" "$prefix/include/GL"
install -m 755 "$target/libminigl_c.so" "$prefix/lib/libminigl_c.so"
install -m 644 "$target/libminigl_c.a" "$prefix/lib/libminigl_c.a"
ln -sf libminigl_c.so "$prefix/lib/libOSMesa.so"
ln -sf libminigl_c.so "$prefix/lib/libOSMesa.so.8"
install -m 644 "$here"/include/GL/*.h "$prefix/include/GL/"
sed -e "s|@PREFIX@|$prefix|" -e "s|@VERSION@|$version|" "$here/minigl.pc.in" >"$prefix/lib/pkgconfig/minigl.pc"
echo "minigl's C library is installed under $prefix (pkg-config: PKG_CONFIG_PATH=$prefix/lib/pkgconfig)"
