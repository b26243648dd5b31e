<?xml version="1.0" encoding="UTF-8"?>
<!--
  Cyclone DDS for every process of the stack on one host (loopback).
  Linux `lo` does not advertise MULTICAST, so by default Cyclone disables multicast and
  allows only 10 participants per host; declaring multicast on lo lifts that limit.
  The domain id is chosen by each process (VTOL_DOMAIN_ID), hence id="any".
  Multicast carries participant discovery only (AllowMulticast spdp): data goes by unicast
  to the processes with a matching reader. With multicast data every process's receive
  thread woke for every sample of every topic; a lockstep hover_nominal step took 1.2-1.8 ms
  of handshakes that way against 0.9-1.0 ms now (docs/BENCHMARKS.md).
  For several hosts (hardware in the loop) use the maps in deploy/hil/ instead.
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" multicast="true"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
    </Discovery>
    <Tracing>
      <Verbosity>warning</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
