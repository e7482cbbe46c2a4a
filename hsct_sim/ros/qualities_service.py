"""The ``qualities`` service (hsct_msgs/Qualities) of the dynamics node: flying qualities over ROS 2.

Served by the node's analysis helper node, next to ``trim`` and ``linearize``, one analysis at a time; the
figures and Levels are :func:`hsct_sim.analysis.qualities.assess_operating_point`'s, through
:func:`hsct_sim.ros.analysis_services.run_qualities`.  Operating point: the running simulation's state and
inputs (``""``/``"current"``), ``"given"`` x0/u0, or the last converged ``"trim"``.
"""
from __future__ import annotations

import json

from hsct_msgs.srv import Qualities

from . import analysis_services as analysis
from . import conversion as messages


def register_qualities(node):
    """Create the service on ``node.analysis_node`` (a DynamicsNode)."""
    return node.analysis_node.create_service(Qualities, "qualities", lambda req, res: handle(node, req, res))


def handle(node, req, res):
    try:
        x0, u0 = node.operating_point(req.operating_point, req.x0, req.u0)
        with node.analysis_lock:
            out = analysis.run_qualities(node.model, x0, u0, req.category)
    except analysis.AnalysisError as exc:
        res.success, res.message = False, str(exc)
        node.get_logger().warning(f"qualities request failed: {exc}")
        return res
    res.success = True
    res.category = out["category"]
    res.figure_names, res.figure_units = out["figure_names"], out["figure_units"]
    res.figure_values = messages.doubles(out["figure_values"])
    res.criterion_names, res.levels = out["criterion_names"], out["levels"]
    res.criterion_notes, res.identification = out["criterion_notes"], out["identification"]
    res.json = json.dumps(out["qualities"].as_dict())
    return res
