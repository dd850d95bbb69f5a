# gimbal-convert (filled in below)
