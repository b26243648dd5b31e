<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS inside the containers of deploy/docker-compose.yml: each container has its
  own network interface on the compose bridge, where multicast discovery works; as on one
  host (cyclonedds.xml), multicast carries discovery only and data goes by unicast to the
  containers that read it. The domain id is left to VTOL_DOMAIN_ID.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
