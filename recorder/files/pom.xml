<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>dev.spacetow</groupId>
    <artifactId>recorder</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>files</artifactId>
  <name>SpaceTow output files</name>
  <description>Output files written safely: claimed and locked before the work, written to a unique temporary
    file, renamed into place when complete; never over an input, a special file or another writer's output.
    Depends on nothing but the JDK.</description>
</project>
