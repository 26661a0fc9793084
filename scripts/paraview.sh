#!/usr/bin/env bash
# SPDX-License-Identifier: BSD-3-Clause
# Optional extra: UrbanLens against Debian 12's ParaView 5.11.
#
# Debian's paraview-dev and libvtk9-dev exclude each other, so ParaView lives
# in a second Debian root (made with mmdebstrap, cached outside the project,
# reused on later runs). The project is bind-mounted into that root at its own
# path, so files written by ./build/bin/urbanlens on this system are read there
# under the same names.
#
#   bash scripts/paraview.sh                  make the root if missing, run the
#                                             ParaView tests (CI runs this)
#   bash scripts/paraview.sh --make-root      only make the root
#   bash scripts/paraview.sh --build-plugin   build the plugin in ./build-paraview
#   bash scripts/paraview.sh --pvpython SCRIPT.py ARGS...
#                                             run a pvpython script in the root
#   bash scripts/paraview.sh --server-test    the city on `mpirun -n 2 pvserver`
#                                             with a pvpython client
#   bash scripts/paraview.sh --shell CMD...   run any command in the root
#
# Needs root (mmdebstrap, chroot, mounts). The cache folder is
# URBANLENS_PARAVIEW_CACHE (default /var/cache/urbanlens-paraview).
set -euo pipefail
project="$(cd "$(dirname "$0")/.." && pwd)"
cache="${URBANLENS_PARAVIEW_CACHE:-/var/cache/urbanlens-paraview}"
root="$cache/bookworm"
stamp="$root/.urbanlens-root"
# ParaView, its Python, a compiler and a virtual X server; then the project's
# own build dependencies (without VTK: ParaView brings its own VTK 9.2).
packages=(
  paraview-dev python3-paraview g++ cmake ninja-build pkg-config xvfb xauth libgl1-mesa-dri
  libcitygml-dev libcgal-dev libproj-dev proj-data libgeographiclib-dev libopenexr-dev
  libgtest-dev libexpat1-dev libcli11-dev libboost-dev libjsoncpp-dev zlib1g-dev
  libopenmpi-dev libpng-dev libjpeg-dev
  libdouble-conversion-dev liblz4-dev liblzma-dev libfreetype-dev libgl2ps-dev libglew-dev libxml2-dev
  libtiff-dev libtheora-dev libutfcpp-dev libgl-dev libx11-dev libpython3-dev
)

if [ "$(id -u)" -ne 0 ]; then
  echo "paraview.sh: must run as root (it makes and enters a Debian root with chroot)" >&2
  exit 1
fi

make_root() {
  mkdir -p "$cache"
  # One maker at a time: a second run waits, then finds the root made.
  exec 9>"$cache/lock"
  flock 9
  local want="${packages[*]}"
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$want" ]; then
    return 0
  fi
  if [ -f "$stamp" ]; then
    # A root made from an older package list: add what is missing in place.
    echo "paraview.sh: updating the ParaView root in $root"
    cp /etc/resolv.conf "$root/etc/resolv.conf" 2>/dev/null || true
    in_root env DEBIAN_FRONTEND=noninteractive sh -c \
      "apt-get update -qq && apt-get install -y -qq --no-install-recommends $want"
    echo "$want" >"$stamp"
    return 0
  fi
  if ! command -v mmdebstrap >/dev/null; then
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends mmdebstrap
  fi
  echo "paraview.sh: making the ParaView root in $root (downloads about 1 GB once)"
  local start=$SECONDS
  rm -rf "$root.partial"
  # A partial root is never left where a later run would take it as made.
  mmdebstrap --quiet --variant=apt --include="$(
    IFS=,
    echo "${packages[*]}"
  )" bookworm "$root.partial"
  echo "$want" >"$root.partial/.urbanlens-root"
  rm -rf "$root"
  mv "$root.partial" "$root"
  echo "paraview.sh: root made in $((SECONDS - start)) s, $(du -sxh "$root" | cut -f1)"
}

# Runs a command in the root, in a private mount namespace: the mounts vanish
# with the command, even when it is killed, and none leaks onto this system.
in_root() {
  local shared=""
  [ -d "$project/../shared" ] && shared="$(cd "$project/../shared" && pwd)"
  # The command starts in the caller's folder where the root sees it (inside
  # the project or shared/), else in the project.
  local here=$PWD
  case "$here/" in
  "$project"/* | "${shared:-/nonexistent}"/*) ;;
  *) here=$project ;;
  esac
  unshare --mount --propagation private -- /bin/bash -s -- "$root" "$project" "$shared" "$here" "$@" <<'EOF'
set -euo pipefail
root=$1 project=$2 shared=$3 here=$4
shift 4
mount -t proc proc "$root/proc"
mount --rbind /dev "$root/dev"
mount --rbind /sys "$root/sys"
mount -t tmpfs tmpfs "$root/tmp"
mkdir -p "$root$project"
mount --bind "$project" "$root$project"
if [ -n "$shared" ]; then
  mkdir -p "$root$shared"
  mount --bind "$shared" "$root$shared"
fi
exec chroot "$root" /usr/bin/env -C "$here" HOME=/tmp "$@"
EOF
}

pvpython_in_root() {
  local plugin=""
  [ -f "$project/build-paraview/lib/UrbanLens/UrbanLens.so" ] &&
    plugin="$project/build-paraview/lib/UrbanLens/UrbanLens.so"
  # -noreset: see scripts/test.sh.
  in_root env URBANLENS_PARAVIEW_PLUGIN="$plugin" \
    xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" pvpython --force-offscreen-rendering "$@"
}

# The plugin (Plugins/ParaView), built in the root against ParaView's VTK
# into ./build-paraview.
build_plugin() {
  local build="$project/build-paraview"
  mkdir -p "$build"
  in_root sh -c "cmake -S '$project/Plugins/ParaView' -B '$build' -G Ninja >'$build/build.log' 2>&1 &&
    ninja -C '$build' -j ${URBANLENS_JOBS:-2} >>'$build/build.log' 2>&1" || {
    tail -30 "$build/build.log" >&2
    echo "paraview.sh: the plugin did not build (log: $build/build.log)" >&2
    return 1
  }
}

# Every XML export of ./build/bin/urbanlens (this system's build) into $1:
# each model as .vtp, .vtm, .vtpc and .glb with what `info --json` and
# `export` report about it, a .glb with the city view's colours, and a
# panorama as .vti. URBANLENS_PARAVIEW_CLI names
# another urbanlens to test (an older build, say).
write_exports() {
  local out=$1 urbanlens="${URBANLENS_PARAVIEW_CLI:-$project/build/bin/urbanlens}" model name format
  rm -rf "$out"
  mkdir -p "$out"
  local models=("$project/Data/CityGML_v2.gml" "$project/Data/berlin_open_data_sample_data.citygml"
    "$project/Data/delft.json")
  # One CityJSON file of the shared data, where this checkout has it.
  [ -f "$project/../shared/data/cityjson/multi_lod.json" ] &&
    models+=("$(cd "$project/../shared/data/cityjson" && pwd)/multi_lod.json")
  for model in "${models[@]}"; do
    name=$(basename "$model")
    name=${name%%.*}
    printf '%s\t%s\n' "$name" "$model" >>"$out/models.txt"
    for format in vtp vtm vtpc glb; do
      "$urbanlens" export "$model" -o "$out/${name}_$format.$format" >"$out/${name}_$format.export.txt" 2>>"$out/warnings.txt"
      "$urbanlens" info "$model" --json >"$out/${name}_$format.info.json" 2>>"$out/warnings.txt"
    done
  done
  # glTF coloured as the city view shades it (export --focus).
  name=berlin_open_data_sample_data_glbfocus
  "$urbanlens" export "$project/Data/berlin_open_data_sample_data.citygml" --focus BLDG_0003000e002837ee \
    -o "$out/$name.glb" >"$out/$name.export.txt" 2>>"$out/warnings.txt"
  cp "$out/berlin_open_data_sample_data_glb.info.json" "$out/$name.info.json"
  xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
    "$urbanlens" panorama "$project/Data/CityGML_v2.gml" --max-size 400 -o "$out/panorama.vti" >/dev/null
}

# `mpirun -n 2 pvserver` in the root and a pvpython client on the loopback
# (TestServer.py): the reader deals the buildings to the two ranks. The
# server ends when its client disconnects; `timeout` bounds both.
server_test() {
  local plugin="$project/build-paraview/lib/UrbanLens/UrbanLens.so"
  local port=$((20000 + RANDOM % 20000))
  mkdir -p "$project/build/paraview-filters"
  in_root env URBANLENS_PARAVIEW_PLUGIN="$plugin" xvfb-run -a -s "-screen 0 1280x1024x24 -noreset" \
    bash -c 'port=$1 test=$2 out=$3
      log=$(mktemp)
      timeout 300 mpirun --allow-run-as-root --oversubscribe -n 2 \
        pvserver --force-offscreen-rendering --server-port="$port" >"$log" 2>&1 &
      server=$!
      for _ in $(seq 120); do grep -q "Accepting connection" "$log" && break; sleep 0.5; done
      status=0
      # The root has no /etc/hosts entry for localhost: the loopback by number.
      timeout 300 pvpython --force-offscreen-rendering "$test" 127.0.0.1 "$port" 2 "$out" || status=$?
      # A client that failed may have left the server waiting for it.
      [ "$status" -eq 0 ] || kill "$server" 2>/dev/null || true
      wait "$server" || true
      [ "$status" -eq 0 ] || cat "$log" >&2
      exit "$status"' -- "$port" "$project/Testing/ParaView/TestServer.py" "$project/build/paraview-filters"
}

# What ./build/bin/urbanlens makes of the models the filters' test runs the
# plugin's filters on (TestFilters.py), into $1.
write_filter_references() {
  local out=$1 urbanlens="${URBANLENS_PARAVIEW_CLI:-$project/build/bin/urbanlens}"
  local single="$project/Data/CityGML_v2.gml" berlin="$project/Data/berlin_open_data_sample_data.citygml"
  local focus=BLDG_0003000e002837ee
  rm -rf "$out"
  mkdir -p "$out"
  local x=(xvfb-run -a -s "-screen 0 1280x1024x24 -noreset")
  "${x[@]}" "$urbanlens" panorama "$single" --max-size 400 -o "$out/panorama_default.vti" >/dev/null
  "${x[@]}" "$urbanlens" panorama "$single" --max-size 300 --layout strip --style edges --generalize 0.5 \
    -o "$out/panorama_strip_edges.vti" >/dev/null
  "$urbanlens" solar "$single" --step 120 -o "$out/solar" --json >"$out/solar.json"
  "$urbanlens" info "$berlin" --json --facades >"$out/berlin.info.json" 2>>"$out/warnings.txt"
  "${x[@]}" "$urbanlens" city "$berlin" --focus $focus --size 64x64 -o "$out/city_ground.png" --json \
    >"$out/city_ground.json" 2>>"$out/warnings.txt"
  "${x[@]}" "$urbanlens" city "$berlin" --focus $focus --metric rank --rank-zones 2,5,10 --size 64x64 \
    -o "$out/city_rank.png" --json >"$out/city_rank.json" 2>>"$out/warnings.txt"
}

case "${1:-}" in
--make-root)
  make_root
  ;;
--build-plugin)
  make_root
  build_plugin
  ;;
--pvpython)
  shift
  make_root
  pvpython_in_root "$@"
  ;;
--server-test)
  make_root
  server_test
  ;;
--shell)
  shift
  make_root
  in_root "$@"
  ;;
"")
  make_root
  start=$SECONDS
  [ -n "${URBANLENS_PARAVIEW_CLI:-}" ] || [ -x "$project/build/bin/urbanlens" ] || bash "$project/scripts/build.sh"
  write_exports "$project/build/paraview-exports"
  # This system's VTK 9.1 lists what every file holds; ParaView must agree.
  /usr/bin/python3 "$project/Testing/ParaView/TestExports.py" --manifest "$project/build/paraview-exports"
  pvpython_in_root "$project/Testing/ParaView/TestExports.py" --check "$project/build/paraview-exports"
  build_plugin
  pvpython_in_root "$project/Testing/ParaView/TestPlugin.py" "$project/build/paraview-exports"
  write_filter_references "$project/build/paraview-filters"
  pvpython_in_root "$project/Testing/ParaView/TestFilters.py" "$project/build/paraview-filters"
  pvpython_in_root "$project/Testing/ParaView/TestRenderSurfaceTypes.py" "$project/build/paraview-filters/surface_types.png"
  server_test
  echo "paraview.sh: ParaView tests took $((SECONDS - start)) s"
  ;;
*)
  echo "paraview.sh: unknown option '$1' (see the header of $0)" >&2
  exit 2
  ;;
esac
