# The NESC F-16's trim parameters: the pilot controls of F16_control.dml, through its own output equations.
provenance: "The two trim controls of the NESC F-16 package (README.html: trim with both flags off by adjusting trimmedPilotControl_throttle and trimmedPilotControl_long; the case scripts trim pitch, throttle and stick, lateral pilot controls 0), through F16_control.dml (rev F) output equations with the augmentation and autopilot off: elevatorDeflection = -25 totalLongCmd, powerLeverAngle = 100 totalThrottle; the totals are the trimmed pilot controls. Limits are the file's minValue/maxValue of the totals (-1..1, throttle 0..1)."
parameters:
  longitudinal:
    description: "trimmedPilotControl_long, pilot longitudinal control (frac, +aft): elevator -25 deg per unit"
    unit: frac
    reference: zero
    limits: [-1.0, 1.0]
    inputs: {elevator: -25.0}
  thrust:
    description: "trimmedPilotControl_throttle (frac): power lever angle 100 % per unit"
    unit: frac
    reference: zero
    limits: [0.0, 1.0]
    inputs: {PLA1: 100.0}
