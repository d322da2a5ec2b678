# tools/hostclient: chromocap-host (libusb)
