#!/bin/sh
# SPDX-License-Identifier: BSD-3-Clause
# Fetches CGAL's sample data (meshes/*.off, points_3/*) from the Debian package
# libcgal-demo without installing it, so tests can read real third-party files.
# Usage: scripts/fetch-cgal-data.sh [cache-dir]   (default: build/cgal-data)
# Afterwards <cache-dir>/data/meshes and <cache-dir>/data/points_3 exist; export
# SURFELKIT_CGAL_DATA=<cache-dir>/data to run the unit tests that read them.
set -eu

dir=${1:-build/cgal-data}
mkdir -p "$dir"
dir=$(cd "$dir" && pwd)

if [ -d "$dir/data/meshes" ] && [ -d "$dir/data/points_3" ]; then
  echo "CGAL data already in $dir/data"
  exit 0
fi

cd "$dir"
# apt-get download keeps whatever version the configured mirrors offer; reuse a
# previously downloaded package so that re-runs work offline.
deb=$(ls libcgal-demo_*.deb 2>/dev/null | head -n 1 || true)
if [ -z "$deb" ]; then
  # A machine that already had every package never ran apt-get update: refresh the
  # package lists once before giving up.
  if ! apt-get download libcgal-demo && ! { apt-get update -q && apt-get download libcgal-demo; }; then
    echo "error: 'apt-get download libcgal-demo' failed (no network, or no Debian mirror configured)" >&2
    exit 1
  fi
  deb=$(ls libcgal-demo_*.deb | head -n 1)
fi

rm -rf pkg
dpkg -x "$deb" pkg
# The package ships the data as one tarball (data.tar.gz in Debian 12); accept an
# .xz tarball or an already unpacked folder as well, in case a later version changes it.
docdir=pkg/usr/share/doc/libcgal-dev
# Only the two folders the tests read: the rest (images, volumes) is large.
if [ -f "$docdir/data.tar.gz" ]; then
  tar -xzf "$docdir/data.tar.gz" data/meshes data/points_3
elif [ -f "$docdir/data.tar.xz" ]; then
  tar -xJf "$docdir/data.tar.xz" data/meshes data/points_3
elif [ -d "$docdir/data" ]; then
  rm -rf data && cp -r "$docdir/data" data
else
  echo "error: $deb has no usr/share/doc/libcgal-dev/data.tar.{gz,xz} nor data/" >&2
  exit 1
fi
rm -rf pkg

if [ ! -d data/meshes ] || [ ! -d data/points_3 ]; then
  echo "error: the CGAL data in $deb lacks meshes/ or points_3/" >&2
  exit 1
fi
echo "CGAL data in $dir/data"
