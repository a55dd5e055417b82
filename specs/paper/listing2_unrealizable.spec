# The paper's Listing 2, in its own wording ("Always do not ...").
# Written for gr1x from the seed paper (Raman & Kress-Gazit, "Automated Feedback For
# Unachievable High-Level Robot Behaviors"); unsynthesizable: the environment keeps the robot from the porch (livelock).

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
pick_up, 0
drop, 0
radio, 1

CompileOptions:
parser: structured

Customs: # List of custom propositions


RegionFile: # Relative path of region description file
firefighting.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
fire, 1
person, 1

======== SPECIFICATION ========

Spec: # Specification in structured English
Robot starts with false
Robot starts in deck
Visit porch
If you are sensing person then do not kitchen
If you are sensing fire then do not living
Always do not (fire and person)
Always do not radio
