# firmware: the appliance program
