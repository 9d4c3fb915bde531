<?xml version="1.0" encoding="EUC-JP"?>
<library name="ÿÿ"/>