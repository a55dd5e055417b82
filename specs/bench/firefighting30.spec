# A 30-sentence variant of the paper's Example 2, for timing the analysis (bench/analyze_bench):
# the fire-fighting robot with more sensors, actions and goals. It is unsynthesizable for the
# reason Example 2 is (a person seen on the porch forces a deadlock); the other 26 sentences
# are not to blame, and the core search must find the 4 that are.

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
pick_up, 1
drop, 1
radio, 1
beep, 1
light, 1
camera, 1
spray, 1

CompileOptions:
parser: structured

Customs: # List of custom propositions
carrying_item
alarmed

RegionFile: # Relative path of region description file
../paper/firefighting.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
person, 1
hazardous_item, 1
smoke, 1
dark, 1

======== SPECIFICATION ========

Spec: # Specification in structured English
Env starts with false
Robot starts in porch with false
If you were in porch then do not hazardous_item
If you were in porch then do not smoke
If you were in bedroom then do not dark
Always not (smoke and dark)
Infinitely often not smoke
Infinitely often not dark
Do pick_up if and only if you are sensing hazardous_item and you are not activating carrying_item
carrying_item is set on pick_up and reset on drop
Do drop if and only if you are in porch and you are activating carrying_item
If you did not activate carrying_item then always not porch
Do radio if and only if you are sensing person
If you are activating radio or you were activating radio then stay there
Do beep if and only if you are sensing smoke
Do light if and only if you are sensing dark
If you are activating light then do not camera
Do camera if and only if you are not sensing dark and you are in living
If you are sensing smoke then do spray
If you are not sensing smoke then do not spray
alarmed is set on smoke and reset on false
If you are activating spray then always not kitchen
Always not (beep and camera)
If you are activating beep then do not light
If you are not activating carrying_item and you are not activating radio then visit living
If you are not activating carrying_item and you are not activating radio then visit bedroom
If you are not activating carrying_item and you are not activating radio then visit dining
If you are activating carrying_item then visit porch
Infinitely often not beep
Visit deck
