"""Topic names and message types the project records (one table, shared by the nodes and the batch recorder).

Names are the dynamics node's (hsct_sim/ros/dynamics_node.py, namespace /hsct), made absolute.
The readers find signals by message *type*, so a log whose topics were
remapped still reads.
"""
FLIGHT_STATE = "/hsct/state"
ACCELEROMETERS = "/hsct/accelerometers"
ENGINES = "/hsct/engines"
MASS = "/hsct/mass"                              # mass, CG and inertia now (they change as propellant burns)
CONTROLS_APPLIED = "/hsct/controls/applied"      # every input the dynamics node integrated, deg
SURFACE_COMMAND = "/hsct/controls/surfaces"
THROTTLE_COMMAND = "/hsct/controls/throttle"
NAMED_COMMAND = "/hsct/controls/named"          # commands of vehicles whose inputs are not the HSCT's fields
VEHICLE_INFO = "/hsct/vehicle_info"
CLOCK = "/clock"

TYPES = {
    FLIGHT_STATE: "hsct_msgs/msg/FlightState",
    ACCELEROMETERS: "hsct_msgs/msg/Accelerometers",
    ENGINES: "hsct_msgs/msg/EngineState",
    MASS: "geometry_msgs/msg/InertiaStamped",
    CONTROLS_APPLIED: "hsct_msgs/msg/NamedInputs",
    SURFACE_COMMAND: "hsct_msgs/msg/SurfaceCommand",
    THROTTLE_COMMAND: "hsct_msgs/msg/ThrottleCommand",
    NAMED_COMMAND: "hsct_msgs/msg/NamedInputs",
    VEHICLE_INFO: "hsct_msgs/msg/VehicleInfo",
    CLOCK: "rosgraph_msgs/msg/Clock",
}

# Topics published once and kept for late joiners (transient-local durability in the QoS we record).
LATCHED = frozenset({VEHICLE_INFO})

BODY_FRAME = "base_link_frd"
# The frame of the mass topic's centre of mass: the vehicle's station datum (body station 0, butt line 0,
# waterline 0) with ROS body axes (FLU: x forward = -BS, y left = -BL, z up = WL), metres.  It moves with the
# structure, so the CG travel as propellant burns shows in ``com``; base_link (at the CG) would hide it.
STATION_FRAME = "station_datum"
