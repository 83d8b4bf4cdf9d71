<?xml version="1.0" encoding="UTF-8"?>
<!-- A Fast DDS 2.x profile (ROS 2's rmw_fastrtps_cpp: FASTRTPS_DEFAULT_PROFILES_FILE)
     that talks to imanav's configs/dds/loopback.xml: UDPv4 on 127.0.0.1 only,
     no shared memory (built-in transports off; Cyclone DDS does not speak
     Fast DDS's shared memory), no multicast (a metatraffic unicast locator of
     its own), discovery through initial peers 127.0.0.1 at the DDSI ports of
     participant indices 0..19. Nothing is sent outside 127.0.0.0/8.
     Tested against imanav by tests/ros2/fastdds (the peer program with its profile option). -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>imanav_loopback_udp</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>20</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="imanav_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>imanav_loopback_udp</transport_id></userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
