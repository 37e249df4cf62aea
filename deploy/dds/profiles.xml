<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS 2.9 profiles of the heli services. Loaded explicitly by heli::dds::Participant
  (load_XML_profiles_file, then create_participant_with_profile): never through
  FASTRTPS_DEFAULT_PROFILES_FILE, which 2.9 reads lazily and applies only to PARTICIPANT_QOS_DEFAULT.

  Network confinement: no participant defined here can send a packet off the machine. Both
  participant profiles disable the built-in transports (which would announce by UDP multicast on
  every interface) and name their own: SHM only, or UDPv4 restricted to 127.0.0.1 with unicast
  discovery on 127.0.0.1. The domain id below is the default; HELI_DOMAIN_ID or the program's
  argument overrides it (ports follow the domain id: 7400 + 250 * domain + offsets).
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- Shared memory between processes of this host; discovery also runs over SHM. -->
      <transport_descriptor>
        <transport_id>heli_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <!-- UDPv4 bound to loopback only: the whitelist keeps unicast and multicast on lo. -->
      <transport_descriptor>
        <transport_id>heli_udpv4_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="shm">
      <domainId>0</domainId>
      <rtps>
        <name>heli_shm</name>
        <userTransports>
          <transport_id>heli_shm</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <participant profile_name="udp_loopback">
      <domainId>0</domainId>
      <rtps>
        <name>heli_udp_loopback</name>
        <userTransports>
          <transport_id>heli_udpv4_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <!-- User data on loopback unicast; ports derived from the domain id. -->
        <defaultUnicastLocatorList>
          <locator>
            <udpv4>
              <address>127.0.0.1</address>
            </udpv4>
          </locator>
        </defaultUnicastLocatorList>
        <builtin>
          <!-- A unicast metatraffic list and no multicast list: no SPDP multicast at all. -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <!-- Discovery by unicast to the well-known ports of participants 0..4 on 127.0.0.1. -->
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!--
      loop_stream: the 1 kHz loop topics (plant state, sensors, commands, references, telemetry).
      Only the newest sample matters and a late one is useless, so no retransmission and no
      queue. Data-sharing AUTOMATIC: the loop types are bounded and plain (fixed arrays and
      numbers), so writer and reader on one host share the writer's history in /dev/shm.
    -->
    <data_writer profile_name="loop_stream">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <data_sharing>
          <kind>AUTOMATIC</kind>
        </data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="loop_stream">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <data_sharing>
          <kind>AUTOMATIC</kind>
        </data_sharing>
      </qos>
    </data_reader>

    <!--
      loop_stream_copy: loop_stream with data-sharing OFF, so samples are serialised and carried
      by the participant's transport (SHM segments or UDP). For the latency benchmarks
      (heli-bench) and for loop readers on another host; same history and reliability.
    -->
    <data_writer profile_name="loop_stream_copy">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="loop_stream_copy">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>BEST_EFFORT</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <data_sharing>
          <kind>OFF</kind>
        </data_sharing>
      </qos>
    </data_reader>
    <!-- latched: state that a late joiner must still get (mode commands, run status). -->
    <data_writer profile_name="latched">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_writer>
    <data_reader profile_name="latched">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>TRANSIENT_LOCAL</kind>
        </durability>
      </qos>
    </data_reader>

    <!--
      heartbeat: one topic per service, written from the service's loop. MANUAL_BY_TOPIC
      because AUTOMATIC / MANUAL_BY_PARTICIPANT loss reports can come ~20 s late in 2.9 with
      several readers per participant; with MANUAL_BY_TOPIC each write renews the lease.
      Lease 0.5 s = 5 periods of the 10 Hz heartbeat. RELIABLE with depth 1: a write never
      waits for a full history (KEEP_LAST replaces), and a lost heartbeat is repaired.
    -->
    <data_writer profile_name="heartbeat">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="heartbeat">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>1</depth>
        </historyQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
        </reliability>
        <durability>
          <kind>VOLATILE</kind>
        </durability>
        <liveliness>
          <kind>MANUAL_BY_TOPIC</kind>
          <lease_duration>
            <sec>0</sec>
            <nanosec>500000000</nanosec>
          </lease_duration>
        </liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>
