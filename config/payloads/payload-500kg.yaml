# Virtual massive payload, thesis Table 2.1 (row 1): used in §2.4.2 (ff-on / ff-off).
# inertia_kgm2: about the centre of mass in the payload frame; three numbers are the diagonal
# (the thesis gives diag[...]), nine would be the full tensor, row-major.
name: payload-500kg
mass_kg: 500            # Table 2.1
inertia_kgm2: [7.47, 7.60, 7.61]   # Table 2.1, diag
