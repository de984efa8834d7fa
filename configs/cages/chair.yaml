# CHAIR of the paper's STEP LADDER-CHAIR example (Fig. 3, 6, 8), as the boards a cage fitter
# would find: two side panels, a seat, a back in two halves (the paper splits the large back
# cage in two, Fig. 3(b)), two aprons under the seat and a low stretcher. 20 mm boards; x is
# the width, y the depth (the back at y = 400), z up. Every board touches another face to face.
units: mm
cages:
  - { name: side_left,   box: [[0, 0, 0], [20, 400, 430]] }
  - { name: side_right,  box: [[380, 0, 0], [400, 400, 430]] }
  - { name: seat,        box: [[0, 0, 430], [400, 400, 450]] }
  - { name: back_lower,  box: [[0, 380, 450], [400, 400, 650]] }
  - { name: back_upper,  box: [[0, 380, 650], [400, 400, 850]] }
  - { name: apron_front, box: [[20, 0, 330], [380, 20, 430]] }
  - { name: apron_back,  box: [[20, 380, 330], [380, 400, 430]] }
  - { name: stretcher,   min: [20, 190, 0], size: [360, 20, 80] }
