# Citations referred to by the short keys used in the other tables.
# Tags used in every table: R = read in the cited source, D = derived from R values
# (arithmetic in the note), E = estimate, low confidence (replace when better data turns up).
buchner1997: "Buchner HHF et al. 1997, Inertial properties of Dutch Warmblood horses, J Biomech 30:653"
payne2005f: "Payne RC, Veenman P, Wilson AM 2005, The role of the extrinsic thoracic limb muscles in equine locomotion, J Anat 206:193"
payne2005h: "Payne RC et al. 2005, Functional specialisation of pelvic limb anatomy in horses, J Anat 206:557"
watson2007: "Watson JC, Wilson AM 2007, Muscle architecture of biceps brachii, triceps brachii and supraspinatus in the horse, J Anat 210:32"
brown2003: "Brown NAT et al. 2003, Architectural properties of distal forelimb muscles in horses, J Morph 258:106"
vanbijlert2024: "van Bijlert PA et al. 2024, Muscle-driven predictive physics simulations of quadrupedal locomotion in the horse, ICB 64:694"
bullimore2006: "Bullimore SR, Burn JF 2006, Dynamically similar locomotion in horses, JEB 209:455"
more2018: "More HL, Donelan JM 2018, Scaling of sensorimotor delays in terrestrial mammals, Proc R Soc B 285"
horse_data: "shared/reference/horse_data.md of this project (compiled from the sources above)"
