# A drive cycle as the lead's speed: EPA urban (UDDS). The host starts stopped 5 m behind the lead.
description: follow a lead driving the EPA urban (UDDS) cycle
duration_s: 1369
host: {speed_kmh: 0, set_speed_kmh: 140, profile: iso15622}
lead: {gap_m: 5, cycle: udds}
