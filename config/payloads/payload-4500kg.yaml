# Virtual massive payload, thesis Table 2.3: HILS 1 and HILS 2 (§2.5).
name: payload-4500kg
mass_kg: 4500           # Table 2.3
inertia_kgm2: [67.22, 68.42, 68.46]   # Table 2.3, diag
