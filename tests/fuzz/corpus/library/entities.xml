<?xml version="1.0"?>
<!DOCTYPE l [<!ENTITY a "aaaa"><!ENTITY b "&a;&a;&a;">]>
<library name="&b;"/>
