#!/usr/bin/env bash
# tests/install/installed_evocpg_test.sh install|package SOURCE BUILD
#   install: the example objective and the example optimiser built against the build tree
#            (-DCMAKE_PREFIX_PATH=BUILD) and run there; then `cmake --install` into a fresh
#            prefix, and both built against it with find_package(evocpg);
#   package: the .deb of scripts/package, unpacked into a fresh root; its Depends are Debian
#            runtime packages only, and every library the program links belongs to one of them.
# Then, with the source and build trees hidden (an empty tmpfs over each, in a private mount
# namespace), the installed evocpg evaluates a walk from its own share/evocpg and runs the
# smoke optimisation over two DDS workers it spawns, writes that run's report with its installed
# scripts, and (install) the examples run their own objective and optimiser: what is
# installed suffices.
set -euo pipefail
mode="$1"
source_tree="$(cd "$2" && pwd)"
build_tree="$(cd "$3" && pwd)"
fail() {
  echo "FAIL: $*" >&2
  exit 1
}
# Outside both trees, which are hidden below.
work="$(mktemp -d /tmp/evocpg-"$mode"-test.XXXXXX)"
trap 'rm -rf "$work"' EXIT

case "$mode" in
  install)
    compiler="$(sed -n 's/^CMAKE_CXX_COMPILER:[A-Z]*=//p' "$build_tree/CMakeCache.txt")"
    # The build tree is a package too: a program of one's own builds against it uninstalled.
    for example in sphere_objective one_plus_lambda_es; do
      cmake -S "$source_tree/examples/$example" -B "$work/build-tree-$example" \
        -DCMAKE_PREFIX_PATH="$build_tree" -DCMAKE_CXX_COMPILER="$compiler" \
        -DCMAKE_BUILD_TYPE=Release >"$work/build-tree-$example-configure.log" 2>&1 ||
        fail "$example does not configure against the build tree: $(cat "$work/build-tree-$example-configure.log")"
      cmake --build "$work/build-tree-$example" -j2 >"$work/build-tree-$example-build.log" 2>&1 ||
        fail "$example does not build against the build tree: $(tail -20 "$work/build-tree-$example-build.log")"
    done
    "$work/build-tree-sphere_objective/evocpg-sphere" run \
      "$source_tree/examples/sphere_objective/sphere.yaml" qea.generations=2 \
      --out "$work/build-tree-sphere-run" >"$work/build-tree-sphere.txt" 2>&1 ||
      fail "the example built against the build tree does not run: $(tail -20 "$work/build-tree-sphere.txt")"
    grep -q 'finished after 3 generations' "$work/build-tree-sphere.txt" ||
      fail "the example built against the build tree: $(tail -20 "$work/build-tree-sphere.txt")"
    cmake --install "$build_tree" --prefix "$work/prefix" >"$work/install.log"
    prefix="$work/prefix"
    for example in sphere_objective one_plus_lambda_es; do
      cmake -S "$source_tree/examples/$example" -B "$work/$example" \
        -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$compiler" \
        -DCMAKE_BUILD_TYPE=Release >"$work/$example-configure.log" ||
        fail "$example does not configure against the installed package: $(cat "$work/$example-configure.log")"
      cmake --build "$work/$example" -j2 >"$work/$example-build.log" 2>&1 ||
        fail "$example does not build against the installed package: $(tail -20 "$work/$example-build.log")"
      cp "$source_tree/examples/$example/"*.yaml "$work/"
    done
    ;;
  package)
    "$source_tree/scripts/package" "$build_tree" "$work/debs" >"$work/debs.txt"
    deb="$(grep '/evocpg_[^/]*\.deb$' "$work/debs.txt")"
    version="$(dpkg-deb -f "$deb" Version)"
    [[ "$(basename "$deb")" == "evocpg_${version}_$(dpkg --print-architecture).deb" ]] ||
      fail "package file name $(basename "$deb")"
    depends="$(dpkg-deb -f "$deb" Depends)"
    [[ -n "$depends" ]] || fail "the package declares no Depends"
    if grep -q -- '-dev\b' <<<"$depends"; then fail "a -dev package in Depends: $depends"; fi
    depended_names="$(sed 's/([^)]*)//g; s/|/,/g' <<<"$depends" | tr ',' '\n' | tr -d ' ')"
    dpkg-deb -x "$deb" "$work/root"
    prefix="$work/root/usr"
    # Each shared library the program and its pagmo module link (their own NEEDED entries;
    # theirs are their packages' concern), by the package that ships it on this machine.
    module="$(find "$prefix" -name evocpg_pagmo.so)"
    [[ -n "$module" ]] || fail "the package holds no evocpg_pagmo.so"
    for elf in "$prefix/bin/evocpg" "$module"; do
      needed="$(objdump -p "$elf" | awk '$1 == "NEEDED" {print $2}')"
      while read -r library path; do
        grep -qxF "$library" <<<"$needed" || continue
        [[ -n "$path" && "$path" != "not" ]] || fail "$library is not found"
        owner="$(dpkg -S "$(readlink -f "$path")" 2>/dev/null || dpkg -S "$path" 2>/dev/null)" ||
          fail "$path belongs to no Debian package"
        owner="${owner%%:*}"
        # Depended on by name, or by a name it provides (as libspdlog1.10 provides -fmt9).
        names="$owner $(dpkg-query -W -f='${Provides}' "$owner" | sed 's/([^)]*)//g; s/,/ /g')"
        satisfied=false
        for name in $names; do
          if grep -qxF "$name" <<<"$depended_names"; then satisfied=true; fi
        done
        $satisfied ||
          fail "$library comes from $owner, which the package does not depend on ($depends)"
      done < <(ldd "$elf" | awk '/=>/ {print $1, $3}')
    done
    [[ "$("$prefix/bin/evocpg" --version)" == *"evocpg $version"* ]] ||
      fail "evocpg --version does not announce the package's version $version"
    ;;
  *) fail "mode $mode" ;;
esac

# The smoke optimisation's best as the build tree computed it (tests/experiments/cli/recorded): an
# installed evocpg must find the same.
smoke_best="$(python3 -c 'import json, sys
print("%.10g" % json.load(open(sys.argv[1]))["summary"]["best"]["fitness"])' \
  "$source_tree/tests/experiments/cli/recorded/smoke.json")"

# The checks, run where neither tree can be seen.
cat >"$work/installed.sh" <<CHECKS
set -euo pipefail
mount -t tmpfs none "$source_tree"
case "$build_tree/" in "$source_tree"/*) ;; *) mount -t tmpfs none "$build_tree" ;; esac
[ -z "\$(ls -A "$source_tree")" ]
evocpg="$prefix/bin/evocpg"
share="$prefix/share/evocpg"
"\$evocpg" config check --for eval "\$share/configs/paper/fig7-uz04.yaml"
"\$evocpg" eval "\$share/configs/paper/fig7-uz04.yaml" walk.duration=2 >"$work/eval.txt"
grep -q '^  time_walked  *2$' "$work/eval.txt"
# A domain of its own, so that concurrent tests' workers never join this run.
"\$evocpg" run "\$share/configs/smoke.yaml" evaluator.domain=$((RANDOM % 200 + 20)) \
  --out "$work/smoke" >"$work/smoke.txt"
grep -q 'finished after 3 generations, 24 evaluations' "$work/smoke.txt"
grep -q '^best fitness $smoke_best ' "$work/smoke.txt"
"\$evocpg" report "$work/smoke" --out "$work/smoke.html" >"$work/report.txt"
# pagmo's algorithms, from the module installed beside the program.
"\$evocpg" run "\$share/configs/benchmarks/dejong_f1.yaml" optimizer.kind=pagmo \
  optimizer.evaluations=40 pagmo.population=10 --out "$work/pagmo" >"$work/pagmo.txt"
grep -q 'finished after 4 generations, 40 evaluations' "$work/pagmo.txt"
grep -q 'data:image/png;base64,' "$work/smoke.html"
if [ -x "$work/sphere_objective/evocpg-sphere" ]; then
  "$work/sphere_objective/evocpg-sphere" run "$work/sphere.yaml" qea.generations=20 \
    --out "$work/sphere-run" >"$work/sphere.txt"
  grep -q 'finished after 21 generations' "$work/sphere.txt"
  "$work/one_plus_lambda_es/evocpg-es" run "$work/es.yaml" --out "$work/es-run" >"$work/es.txt"
  grep -q 'finished after 500 generations, 2000 evaluations' "$work/es.txt"
fi
CHECKS
# A private mount namespace: as an unprivileged user through a user namespace, else as root.
isolate=(unshare --user --map-root-user --mount)
if ! "${isolate[@]}" true 2>/dev/null; then
  if [ "$(id -u)" -eq 0 ]; then isolate=(unshare --mount); else isolate=(sudo -n unshare --mount); fi
  "${isolate[@]}" true || fail "no private mount namespace to hide the trees in (${isolate[*]})"
fi
"${isolate[@]}" bash "$work/installed.sh" >"$work/installed.log" 2>&1 ||
  fail "the installed evocpg, with the source and build trees hidden: $(tail -30 "$work/installed.log")"
echo "installed evocpg ($mode) works without the source and build trees"
