# Virtual massive payload, thesis Table 2.1 (row 2): used in §2.4.1 (hils-validity) and as one
# of the two further HILS runs of §2.5.1 (hils1-3000kg).
name: payload-3000kg
mass_kg: 3000           # Table 2.1
inertia_kgm2: [44.82, 45.61, 45.64]   # Table 2.1, diag
