"""The package's layers: imports point down only, ROS stays in ros/, logs stay pure I/O, no import cycles.

Read from the source (every import statement, function-level ones included), so an import hidden
inside a function counts as much as one at the top of a module.
"""
from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "hsct_sim"

# Bottom to top; a module may import its own layer and the layers below it.
LAYERS = ("core", "vehicle", "control", "sim", "analysis", "tp2835", "recording", "report", "campaign", "gym", "ros", "app")
ROS_MODULES = ("rclpy", "hsct_msgs", "rosgraph_msgs", "std_msgs", "std_srvs", "sensor_msgs", "nav_msgs",
               "geometry_msgs", "tf2_msgs", "builtin_interfaces", "rcl_interfaces", "launch", "launch_ros")
# Logs are pure I/O: reading or writing one never runs the model.
RECORDING_MAY_NOT_IMPORT = ("sim", "analysis", "tp2835", "control")


def module_name(path: Path) -> str:
    parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports(path: Path):
    """(absolute module imported, line) for every import statement of a file."""
    name = module_name(path)
    package = name.split(".") if path.name == "__init__.py" else name.split(".")[:-1]
    for node in ast.walk(ast.parse(path.read_text(), str(path))):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield alias.name, node.lineno
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = ".".join(package[:len(package) - node.level + 1] + ([node.module] if node.module else []))
            else:
                base = node.module
            yield base, node.lineno
            for alias in node.names:             # "from . import state" imports the module hsct_sim.core.state
                yield f"{base}.{alias.name}", node.lineno


MODULES = {module_name(p): p for p in PACKAGE.rglob("*.py")}


def layer_of(module: str):
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[0] == "hsct_sim" and parts[1] in LAYERS else None


def internal_edges():
    for name, path in MODULES.items():
        for target, line in imports(path):
            if target in MODULES and target != name:
                yield name, target, line


def test_every_module_is_in_a_layer():
    loose = [n for n in MODULES if n != "hsct_sim" and layer_of(n) is None]
    assert not loose, f"modules outside the layers {LAYERS}: {loose}"


def test_imports_point_down():
    up = [f"{src} (line {line}) imports {dst}" for src, dst, line in internal_edges()
          if src != "hsct_sim" and LAYERS.index(layer_of(dst)) > LAYERS.index(layer_of(src))]
    assert not up, "imports that point up a layer:\n" + "\n".join(up)


def test_only_the_ros_layer_imports_ros():
    bad = [f"{n} (line {line}) imports {t}" for n, p in MODULES.items() if layer_of(n) != "ros"
           for t, line in imports(p) if t.split(".")[0] in ROS_MODULES]
    assert not bad, "\n".join(bad)


def test_recording_never_imports_the_simulation():
    bad = [f"{src} (line {line}) imports {dst}" for src, dst, line in internal_edges()
           if layer_of(src) == "recording" and layer_of(dst) in RECORDING_MAY_NOT_IMPORT]
    assert not bad, "\n".join(bad)


def test_no_import_cycles():
    graph = {n: set() for n in MODULES}
    for src, dst, _ in internal_edges():
        if src != "hsct_sim" and not (dst == "hsct_sim" or src.startswith(dst + ".")):  # a package's own __init__
            graph[src].add(dst)
    index, low, stack, on, cycles = {}, {}, [], set(), []

    def visit(v):                                    # Tarjan's strongly connected components
        index[v] = low[v] = len(index)
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                cycles.append(sorted(comp))
    for v in graph:
        if v not in index:
            visit(v)
    assert not cycles, f"import cycles: {cycles}"


def test_the_resolver_sees_relative_and_function_level_imports():
    """The checks above are only as good as the edges they get: known imports must be among them."""
    edges = {(src, dst) for src, dst, _ in internal_edges()}
    assert ("hsct_sim.vehicle.model", "hsct_sim.core.state") in edges          # from ..core import state as S
    assert ("hsct_sim.app.commands.replay", "hsct_sim.ros.replay_node") in edges  # inside run()
