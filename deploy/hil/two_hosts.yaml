# Hardware-in-the-loop partition: the plant and sensing on the simulation host, the flight
# software on the flight computer. Addresses are the hosts' own (for the namespace test:
# the veth ends it creates). Cyclone discovers peers by unicast only (no multicast across
# the link), with participant indices so each host accepts several processes.
hosts:
  sim:
    address: 10.77.0.1
    components: [plant, sensing, scenario, recorder]
  flight:
    address: 10.77.0.2
    components: [controller, allocator, detector, identifier]
