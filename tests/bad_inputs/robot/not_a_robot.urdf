<?xml version="1.0"?>
<html><body>404 not found</body></html>
