<?xml version="1.0" encoding="UTF-8" ?>
<!-- hsct_sim's default Fast DDS participant profile: every node listens on loopback only.
     Applied by the nodes, `hsct-sim launch` and the launch file through FASTDDS_DEFAULT_PROFILES_FILE, with
     ROS_AUTOMATIC_DISCOVERY_RANGE=SYSTEM_DEFAULT, unless the user chose a profile or a range of their own
     (hsct_sim/ros/environment.py; README "DDS on loopback").  Shared memory between processes of this host and
     UDPv4 on 127.0.0.1 only; no built-in transport (they bind 0.0.0.0).  Discovery: no multicast; announcements
     go by unicast to the discovery ports of the first 32 participants of the domain on 127.0.0.1 (every
     participant announces to all of those, so any two of them meet), where plain ROS 2 processes of this host
     listen too. -->
<dds xmlns="http://www.eprosima.com">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hsct_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>hsct_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="hsct_loopback" is_default_profile="true">
      <rtps>
        <userTransports>
          <transport_id>hsct_shm</transport_id>
          <transport_id>hsct_udp_loopback</transport_id>
        </userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
