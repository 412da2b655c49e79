<?xml version="1.0" encoding="UTF-8" ?>
<!--
  despin Fast DDS profiles, loopback only (the default for every program and test).

  Transport: one UDPv4 transport whose interface whitelist is 127.0.0.1, builtin transports
  (UDPv4 on every interface + shared memory) off, discovery by unicast to 127.0.0.1 only,
  no multicast locator anywhere. Derived from the verified ../shared/dds-loopback/fastdds.xml
  (Fast DDS 2.9.1 <-> Cyclone DDS 0.10.2 on 127.0.0.1). despin::dds::Participant checks the
  loaded participant QoS against exactly these rules before it creates anything.

  Load with: export FASTRTPS_DEFAULT_PROFILES_FILE=<path to this file>
  Data profiles are described in deploy/dds/README.md and docs/dds.md.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>despin_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <!-- initial peers probe participant ids 0..31 on 127.0.0.1: every despin process of
             one run (about 8) and the ground segment find each other. -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="despin_participant" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>despin_udp_loopback</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <!-- Participant announcements every 0.5 s (default 3 s). Fast DDS 2.9 sends a new
               participant's first announcement before it listens, so a peer's immediate answer
               can be lost, and the peer answers a known participant no more: the newcomer then
               learns of it only from its next periodic announcement. Under load that cost a
               run's start 3 s in about half the runs; now at most 0.5 s (docs/console.md,
               "Performance"). -->
          <discovery_config>
            <leaseAnnouncement><sec>0</sec><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>

    <!-- Pulse-cycle topics (TwinState, PointingDisturbance, AimCommand, PulseResult,
         RotationMeasurement): every sample matters (lockstep, bit-identical streams), so
         reliable. Writers keep the last 1024 per instance: 10 s at 100 Hz, so a reader cut off
         by a link outage that long (the ground recorder, docs/hil.md) still gets every sample
         when the link is back; readers keep 64, far more than the one-or-two-pulse pipeline. The services' readers are volatile (a late
         joiner starts from the next pulse; the scenario and run control are latched
         separately). The writers are transient-local so that a transient-local reader (the
         ground recorder) gets from the history what the writer sent before the reader's side
         of the match was complete: Fast DDS counts a reader as matched as soon as it has
         the reader's announcement, while Cyclone DDS drops data from a writer it has not
         matched yet, and a volatile reader never asks for it again (docs/mcap.md). -->
    <data_writer profile_name="despin_pulse_cycle">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
          <announcement_period><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <!-- Heartbeat every 100 ms (default 3 s): a sample lost on the wire is re-sent within
           ~0.1 s, and readers that acknowledge only on a heartbeat (Cyclone DDS, the
           recorder) confirm quickly, so a service's wait for acknowledgements at STOP ends. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- As deep as the writers' history: a reader outside the lockstep loop (the supervisor)
         may lag a loaded host's scheduling by up to 1024 samples, and a flood of refused
         samples from a forging writer on the same instance (docs/security.md) does not push
         a real one out before it is taken. -->
    <data_reader profile_name="despin_pulse_cycle">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- MeritMap: low rate, large (n*n floats, fragmented), only the newest is of use. -->
    <data_writer profile_name="despin_bulk">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="despin_bulk">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>2</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- ScenarioAnnouncement: latched. Transient-local keep-last 1 per instance: a service
         that starts (or restarts) after the front door announced still gets the scenario. -->
    <data_writer profile_name="despin_latched">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="despin_latched">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- RunControl: latched as well, so the last command per target is the run state a
         late-joining service sees (START, PAUSE, ...); kept as its own profile so commands
         can change policy without touching the scenario. -->
    <data_writer profile_name="despin_command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <!-- Readers keep 16 per target: commands given in quick succession (the operator's
         RELEASE FIRE then PAUSE, docs/console.md) are all taken, none overwritten. -->
    <data_reader profile_name="despin_command">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>16</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- OperatorAction (and later event logs): every event matters and a late reader wants
         the recent ones: reliable, transient-local, deep writer history. Published by the
         ground console (Cyclone DDS mirror in common/cyclone/); no onboard reader yet. -->
    <data_writer profile_name="despin_log">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1024</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="despin_log">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>

    <!-- ServiceStatus: latched heartbeat, one instance per service. Deadline 1 s per
         instance (services beat at >= 2 Hz) and automatic liveliness with a 1 s lease:
         a stalled or dead service shows up as a counted deadline miss / liveliness loss. -->
    <data_writer profile_name="despin_health">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>1</sec></max_blocking_time>
        </reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>1</sec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
          <announcement_period><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="despin_health">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <deadline><period><sec>1</sec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
  </profiles>
</dds>
