# A drive cycle as the lead's speed: WLTC class 3b. The host starts stopped 5 m behind the lead.
description: follow a lead driving the WLTC class 3b cycle
duration_s: 1800
host: {speed_kmh: 0, set_speed_kmh: 140, profile: iso15622}
lead: {gap_m: 5, cycle: wltc_3b}
