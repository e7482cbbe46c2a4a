"""The nodes' common base: the ``hsct`` namespace and parameters taken as given (launch file, YAML, -p)."""
from __future__ import annotations

from rclpy.node import Node


class ConfiguredNode(Node):
    """A node whose parameters are declared from the overrides it is started with; ``self.params`` holds them.

    The nodes check the names themselves, against their configuration classes, so that an unknown or
    misspelt parameter is an error that names it rather than a silent default.
    """

    def __init__(self, name: str, **kwargs):
        kwargs.setdefault("namespace", "hsct")
        super().__init__(name, allow_undeclared_parameters=True,
                         automatically_declare_parameters_from_overrides=True, **kwargs)
        self.params = {key: p.value for key, p in self._parameters.items()}
