<?xml version="1.0" encoding="UTF-8"?>
<!--
  Fast DDS 2.9 profiles of the heli services. Loaded explicitly by heli::dds::Participant
  (load_XML_profiles_file, then create_participant_with_profile): never through
  FASTRTPS_DEFAULT_PROFILES_FILE, which 2.9 reads lazily and applies only to PARTICIPANT_QOS_DEFAULT.

  Network confinement: no participant defined here can send a packet off the machine. The two
  host profiles (shm, udp_loopback) disable the built-in transports (which would announce by UDP multicast on
  every interface) and name their own: SHM only, or UDPv4 restricted to 127.0.0.1 with unicast
  discovery on 127.0.0.1. The domain id below is the default; HELI_DOMAIN_ID or the program's
  argument overrides it (ports follow the domain id: 7400 + 250 * domain + offsets). The
  compose_ profiles are for the heli containers on a bridge network, refused elsewhere (below).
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
      <transport_descriptor>
        <transport_id>heli_udpv4_compose</transport_id>
        <type>UDPv4</type>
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
      compose_bridge, compose_bridge_ds: for the services in containers on a compose bridge
      network only (deploy/compose/). Such a container has two interfaces, lo and the bridge's
      veth, and UDPv4 without a whitelist uses both: discovery multicast reaches only the
      containers of that network (2.9's whitelist takes addresses, and the bridge address is
      known only at run time). On a host the same profile would multicast on every interface,
      so heli::dds::Participant refuses the compose_ profiles outside the heli image (which sets
      HELI_IN_CONTAINER=1).
      compose_bridge: simple discovery, SPDP multicast inside the bridge network.
    -->
    <participant profile_name="compose_bridge">
      <domainId>0</domainId>
      <rtps>
        <name>heli_compose_bridge</name>
        <userTransports>
          <transport_id>heli_udpv4_compose</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
      </rtps>
    </participant>

    <!--
      compose_bridge_ds: discovery through the Discovery Server container (`fastdds discovery -i 0`
      at 172.30.42.2:11811, the compose file's static address): no multicast at all. The
      server's GUID prefix is the one 2.9 derives from server id 0.
    -->
    <participant profile_name="compose_bridge_ds">
      <domainId>0</domainId>
      <rtps>
        <name>heli_compose_bridge_ds</name>
        <userTransports>
          <transport_id>heli_udpv4_compose</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator>
                    <udpv4>
                      <address>172.30.42.2</address>
                      <port>11811</port>
                    </udpv4>
                  </locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
    <!--
      loop_stream: the 1 kHz loop topics (plant state, sensors, commands, references, telemetry).
      Only the newest sample matters and a late one is useless, so no retransmission and no
      queue: the services' readers keep the last 1. Data-sharing AUTOMATIC: the loop types are
      bounded and plain (fixed arrays and numbers), so writer and reader on one host share the
      writer's history in /dev/shm and a write allocates nothing.
      The writer keeps the last 64 (= the depth of heli_supervisor_record): a data-sharing
      reader's history only points into the writer's pool, so this is how far the supervisor's
      recording may lag behind the stream before a sample is overwritten. It costs 64 pool
      slots per writer and no copies; readers of depth 1 still see only the newest.
    -->
    <data_writer profile_name="loop_stream">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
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
      (heli-bench) and for loop readers on another host; same reliability, the writer keeps 1
      (each reader copies into its own history). In 2.9 every write through the SHM transport
      allocates on the writing thread (3 per write).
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
    <!--
      heli_supervisor_record: the supervisor's readers of the loop topics (it records every
      sample, so KEEP_LAST 64 where the services keep 1). Data-sharing AUTOMATIC, so that no
      loop writer has a reader served by the transport: a sample that goes through the SHM
      transport costs the writing loop 3 heap allocations per write in 2.9
      (SharedMemTransport::copy_to_shared_buffer). Needs the loop_stream writer's depth 64
      above. heli-supervisor refuses a profiles file without it.
      With a writer on loop_stream_copy it falls back to the transport.
    -->
    <data_reader profile_name="heli_supervisor_record">
      <topic>
        <historyQos>
          <kind>KEEP_LAST</kind>
          <depth>64</depth>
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
      latched: state that a late joiner must still get (mode commands, run status).
      heartbeatPeriod 0.1 s instead of 2.9's 3 s: discovery matches the two sides one at a time,
      so a sample written when the writer already knows the reader but the reader does not yet
      know the writer is dropped by the reader and repaired only at the writer's next periodic
      heartbeat. With 3 s that held a mode=run back 2.5 s in a CI run (the supervisor then failed
      safe on the plant's heartbeat); 0.1 s bounds the repair to one heartbeat of the services.
    -->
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
      <times>
        <heartbeatPeriod>
          <sec>0</sec>
          <nanosec>100000000</nanosec>
        </heartbeatPeriod>
      </times>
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
      Lease 0.5 s = 5 periods of the 10 Hz heartbeat: a lost heartbeat is not repaired, the
      next one 0.1 s later renews the lease. BEST_EFFORT, depth 1 (data-sharing by default, the
      type is plain): in 2.9 a RELIABLE write costs the service loop ~10 heap allocations
      (StatefulWriter internals) and every take an ACKNACK through the SHM transport (3 more),
      which would break the loops' zero-allocation budget.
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
          <kind>BEST_EFFORT</kind>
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
          <kind>BEST_EFFORT</kind>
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
