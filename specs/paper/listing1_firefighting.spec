# The paper's Listing 1: the fire-fighting robot (an excerpt of its specification).
# Written for gr1x from the seed paper (Raman & Kress-Gazit, "Automated Feedback For
# Unachievable High-Level Robot Behaviors"); synthesizable.

======== SETTINGS ========

Actions: # List of action propositions and their state (enabled = 1, disabled = 0)
pick_up, 1
drop, 1
radio, 1

CompileOptions:
parser: structured

Customs: # List of custom propositions
carrying_item

RegionFile: # Relative path of region description file
firefighting.regions

Sensors: # List of sensor propositions and their state (enabled = 1, disabled = 0)
person, 1
hazardous_item, 1

======== SPECIFICATION ========

Spec: # Specification in structured English
# Initial conditions
Env starts with false
Robot starts in porch with false
# Assumptions about the environment
If you were in porch then do not person
If you were in porch then do not hazardous_item
# Define robot safety including how to pick up
Do pick_up if and only if you are sensing hazardous_item and you are not activating carrying_item
If you did not activate carrying_item then always not porch
# Define when and how to radio
Do radio if and only if you are sensing person
If you are activating radio or you were activating radio then stay there
# Patrol goals
If you are not activating carrying_item and you are not activating radio then visit dining
