# Generated from deploy/topology/despin.topology by `despin topology launch`: do not edit.
# despin distributed run: the processes and their flags (plain launch description).
# One line per process: NAME  COMMAND...   ($DOMAIN = DDS domain id, $PROFILE = Fast DDS
# profile file, $TARGET = target id; deploy/launch/run.sh substitutes them).
#
# Wiring (topics and QoS in docs/dds.md):
#   despin [onboard, supervisor]
#       writes ScenarioAnnouncement, RunControl
#       reads  TwinState, PointingDisturbance, AimCommand, PulseResult, PlantTruth, ServiceStatus, RunControl
#   despin-twin [onboard, always]
#       writes TwinState, MissionForecast, ServiceStatus
#       reads  PulseResult, RotationMeasurement, ServiceStatus, ScenarioAnnouncement, RunControl
#   despin-jitter [onboard, always]
#       writes PointingDisturbance, ServiceStatus
#       reads  TwinState, ScenarioAnnouncement, RunControl
#   despin-optimiser [onboard, always]
#       writes AimCommand, MeritMap, ServiceStatus
#       reads  TwinState, ScenarioAnnouncement, RunControl
#   despin-tracer [onboard, always]
#       writes PulseResult, ServiceStatus
#       reads  TwinState, AimCommand, PointingDisturbance, ScenarioAnnouncement, RunControl
#   despin-plant [onboard, closed loop]
#       writes RotationMeasurement, PlantTruth, ServiceStatus
#       reads  AimCommand, PointingDisturbance, TwinState, ScenarioAnnouncement, RunControl
#   despin-recorder [ground, recording]
#       writes ServiceStatus
#       reads  every topic
#   despin-replay [ground, by hand]
#       writes RotationMeasurement
#       reads  RotationMeasurement, ServiceStatus
#   despin-console [ground, console]
#       writes RunControl, OperatorAction, Alarm
#       reads  every topic
#
# Order does not matter: every service waits for its peers (--discovery-timeout) and for
# RunControl START. `despin run SCENARIO --mode distributed` starts the 'always' services
# itself (and despin-plant in closed-loop runs, despin-recorder when recording).
despin-twin  despin-twin --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers despin
despin-jitter  despin-jitter --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers despin
despin-optimiser  despin-optimiser --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers despin
despin-tracer  despin-tracer --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers despin
# closed-loop scenarios only (resync policy reset or filter): uncomment
# despin-plant  despin-plant --domain $DOMAIN --dds-profile $PROFILE --target-id $TARGET --observers despin
