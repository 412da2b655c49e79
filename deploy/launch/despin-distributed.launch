# despin distributed run: the processes and their flags (plain launch description).
# One line per process: NAME  COMMAND...   ($DOMAIN = DDS domain id, $PROFILE = Fast DDS
# profile file, $TARGET = target id, $SCENARIO = scenario file; run.sh substitutes them).
#
# Wiring (DESIGN §1; topics and QoS in docs/dds.md):
#   despin-twin       writes TwinState             reads PulseResult, ServiceStatus
#   despin-jitter     writes PointingDisturbance   reads TwinState
#   despin-optimiser  writes AimCommand, MeritMap  reads TwinState
#   despin-tracer     writes PulseResult           reads TwinState, AimCommand, PointingDisturbance
#   front door        writes ScenarioAnnouncement, RunControl (latched); reads everything
#
# Order does not matter: every service waits for its peers (--discovery-timeout) and for
# RunControl START. `despin run SCENARIO --mode distributed` starts exactly these four itself.
despin-twin       despin-twin      --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers 1
despin-jitter     despin-jitter    --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers 1
despin-optimiser  despin-optimiser --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers 1
despin-tracer     despin-tracer    --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers 1
