#!/usr/bin/env python3
"""Checks solvo's include graph against its layers (docs/design.md, "Layers").

Layers, each using only itself and those it names:
  core      core/ (not sph/, geometry/)       -> core
  sph       core/sph/                         -> core, sph
  geometry  core/geometry/                    -> core, sph, geometry
  backends  backends/                         -> core, backends
  plugins   plugins/                          -> core, sph, geometry, plugins
  apps      apps/                             -> core, sph, geometry, plugins, apps
A plugin includes its own folder's headers and the public headers (an include/ folder) of
another plugin, never another plugin's private files.

Usage: check_layers.py ROOT [--inject FILE:HEADER]...
--inject pretends that FILE (relative to ROOT) includes "HEADER", to show that the check
fails on a bad include. Exit 0 when the graph keeps the layers, 1 with one line per
violation otherwise.
"""
import os
import re
import sys

ALLOWED = {
    "core": {"core"},
    "sph": {"core", "sph"},
    "geometry": {"core", "sph", "geometry"},
    "backends": {"core", "backends"},
    "plugins": {"core", "sph", "geometry", "plugins"},
    "apps": {"core", "sph", "geometry", "plugins", "apps"},
}
SOURCE = re.compile(r"\.(hpp|cpp|h|cu|cuh|inl)$")
INCLUDE = re.compile(r'^\s*#\s*include\s*"([^"]+)"', re.M)


def layer_of(rel):
    """The layer of a file by its path relative to the root, or None outside the layers."""
    parts = rel.split("/")
    if parts[0] == "core":
        if len(parts) > 1 and parts[1] in ("sph", "geometry"):
            return parts[1]
        return "core"
    if parts[0] in ("backends", "plugins", "apps"):
        return parts[0]
    return None


def include_roots(root):
    """Folders that hold headers included as "solvo/...": (folder, layer)."""
    roots = [("core/include", "core"), ("core/sph/include", "sph"),
             ("core/geometry/include", "geometry")]
    for base in ("backends", "plugins"):
        for name in sorted(os.listdir(os.path.join(root, base))):
            inc = os.path.join(base, name, "include")
            if os.path.isdir(os.path.join(root, inc)):
                roots.append((inc, base))
    return roots


def resolve(root, rel, header, roots):
    """(path relative to root, layer) of `header` included from `rel`, or None (a generated
    or external header)."""
    here = os.path.dirname(rel)
    local = os.path.normpath(os.path.join(here, header))
    if os.path.isfile(os.path.join(root, local)):
        return local, layer_of(local)
    for folder, layer in roots:
        path = os.path.join(folder, header)
        if os.path.isfile(os.path.join(root, path)):
            return path, layer
    return None


def plugin_folder(rel):
    parts = rel.split("/")
    return parts[1] if parts[0] == "plugins" and len(parts) > 2 else None


def main(argv):
    if len(argv) < 2:
        print(__doc__)
        return 2
    root = os.path.abspath(argv[1])
    injected = {}
    rest = argv[2:]
    while rest:
        if rest[0] != "--inject" or len(rest) < 2 or ":" not in rest[1]:
            print("usage: check_layers.py ROOT [--inject FILE:HEADER]...")
            return 2
        f, h = rest[1].split(":", 1)
        injected.setdefault(f, []).append(h)
        rest = rest[2:]
    roots = include_roots(root)
    violations = []
    checked = 0
    for top in ("core", "backends", "plugins", "apps"):
        for dirpath, _, files in os.walk(os.path.join(root, top)):
            for name in sorted(files):
                if not SOURCE.search(name):
                    continue
                rel = os.path.relpath(os.path.join(dirpath, name), root)
                layer = layer_of(rel)
                with open(os.path.join(root, rel), encoding="utf-8", errors="replace") as f:
                    headers = INCLUDE.findall(f.read()) + injected.get(rel, [])
                checked += 1
                for header in headers:
                    found = resolve(root, rel, header, roots)
                    if not found:
                        continue
                    path, target = found
                    if target not in ALLOWED[layer]:
                        violations.append(f"{rel}: includes \"{header}\" ({path}, layer "
                                          f"{target}); {layer} may use only "
                                          f"{', '.join(sorted(ALLOWED[layer]))}")
                        continue
                    mine, theirs = plugin_folder(rel), plugin_folder(path)
                    if mine and theirs and mine != theirs and "/include/" not in "/" + path:
                        violations.append(f"{rel}: includes \"{header}\", a private file of "
                                          f"plugin folder {theirs}; share it through the sph "
                                          f"layer or that plugin's include/ folder")
    for v in violations:
        print(v)
    print(f"check_layers: {checked} files, {len(violations)} violations")
    return 1 if violations else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
