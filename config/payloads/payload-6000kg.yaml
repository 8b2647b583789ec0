# Virtual massive payload of 6000 kg: the thesis (§2.5.1) ran a HILS with it but gives only the
# mass. Its inertia is derived, not quoted: Tables 2.1 and 2.3 keep I/m constant
# (7.47/500 = 44.82/3000 = 67.22/4500 = 0.01494 m^2 to 4 digits; likewise for the other two
# axes), i.e. the same geometry with the density scaled. So I(6000) = 6000/4500 * Table 2.3:
#   67.22 * 4/3 = 89.627, 68.42 * 4/3 = 91.227, 68.46 * 4/3 = 91.280.
name: payload-6000kg
mass_kg: 6000           # thesis §2.5.1
inertia_kgm2: [89.627, 91.227, 91.280]   # derived as above (assumption: I/m as Tables 2.1/2.3)
