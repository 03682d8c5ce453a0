# A drive cycle as the lead's speed: EPA aggressive (US06). The host starts stopped 5 m behind the lead.
description: follow a lead driving the EPA aggressive (US06) cycle
duration_s: 600
host: {speed_kmh: 0, set_speed_kmh: 140, profile: iso15622}
lead: {gap_m: 5, cycle: us06}
