#!/usr/bin/env python3
"""Checks the project's folders against the layer table of docs/design.md: no library links,
and no source file includes, a folder of a layer above its own.

  check_layers.py --design docs/design.md --graph <build>/evocpg_link_graph.txt --source-root .

The graph is what CMake writes at configure time (cmake/evocpg_link_graph.cmake): one line per
target, `<target> <folder> <evocpg targets it links>...`. A layer's row names its folders and
its targets in backquotes (a target is in the layer that names it, else in its folder's); the
rows go from the bottom layer up, and a folder may use its own layer and those above it in the
table.
"""
import argparse
import os
import re
import sys


def layer_rows(design_path):
    """The table under '## Layers': one list of backquoted names per row, bottom layer first."""
    rows, inside = [], False
    with open(design_path, encoding="utf-8") as design:
        for line in design:
            if line.startswith("## "):
                inside = line.strip() == "## Layers"
                continue
            if inside and line.startswith("|") and not line.startswith("|---"):
                cells = line.split("|")
                if len(cells) > 2 and cells[1].strip() != "layer":
                    rows.append((cells[1].strip(), re.findall(r"`([^`]+)`", cells[2])))
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--design", required=True)
    parser.add_argument("--graph", required=True)
    parser.add_argument("--source-root", required=True)
    args = parser.parse_args()

    rows = layer_rows(args.design)
    if not rows:
        sys.exit(f"{args.design}: no '## Layers' table")
    layer_of_folder, documented_targets = {}, {}
    for index, (name, tokens) in enumerate(rows):
        for token in tokens:
            if re.fullmatch(r"evocpg(_\w+)?", token):
                documented_targets[token] = index
            elif os.path.isdir(os.path.join(args.source_root, token.rstrip("/"))):
                layer_of_folder[token.rstrip("/")] = index

    def layer_of(path):
        best = None
        for folder in layer_of_folder:
            if (path == folder or path.startswith(folder + "/")) and (
                    best is None or len(folder) > len(best)):
                best = folder
        return None if best is None else layer_of_folder[best]

    def layer_of_target(target):
        if target in documented_targets:
            return documented_targets[target]
        return layer_of(graph[target][0])

    errors = []
    graph = {}
    with open(args.graph, encoding="utf-8") as lines:
        for line in lines:
            words = line.split()
            if words:
                graph[words[0]] = (words[1], words[2:])
    for target, (folder, linked) in sorted(graph.items()):
        own = layer_of_target(target)
        if own is None:
            errors.append(f"{target} ({folder}/) is in no layer of {args.design}")
            continue
        for dependency in linked:
            if dependency not in graph:
                continue  # a build setting of the root folder (warnings, floating point)
            theirs = layer_of_target(dependency)
            if theirs is not None and theirs > own:
                errors.append(f"{target} ({rows[own][0]}) links {dependency} "
                              f"({rows[theirs][0]}), a layer above it")
    for target, layer in sorted(documented_targets.items()):
        if target not in graph:
            errors.append(f"{args.design} names {target} in layer '{rows[layer][0]}', "
                          "which is no target")

    include = re.compile(r'^\s*#\s*include\s+"([^"]+)"')
    checked = 0
    for folder in sorted(layer_of_folder):
        own = layer_of(folder)
        for directory, _, files in os.walk(os.path.join(args.source_root, folder)):
            for file in sorted(files):
                if not file.endswith((".cpp", ".hpp", ".h")):
                    continue
                path = os.path.join(directory, file)
                relative = os.path.relpath(path, args.source_root)
                if layer_of(os.path.dirname(relative)) != own:
                    continue  # a sub-folder of a layer of its own is checked as that one
                checked += 1
                with open(path, encoding="utf-8") as source:
                    for number, text in enumerate(source, 1):
                        match = include.match(text)
                        if not match:
                            continue
                        theirs = layer_of(os.path.dirname(match.group(1)))
                        if theirs is not None and theirs > own:
                            errors.append(f"{relative}:{number}: includes {match.group(1)} "
                                          f"({rows[theirs][0]}) from {rows[own][0]}")
    for error in errors:
        print(error)
    if errors:
        sys.exit(1)
    print(f"{len(graph)} targets and {checked} files keep to the {len(rows)} layers")


if __name__ == "__main__":
    main()
