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
  <artifactId>bench</artifactId>
  <name>SpaceTow benchmarks</name>
  <description>The speed-versus-accuracy study, the standard scenes, the extremes and the fuzzers of user files.</description>
  <dependencies>
    <dependency>
      <groupId>dev.spacetow</groupId>
      <artifactId>files</artifactId>
    </dependency>
    <dependency>
      <groupId>dev.spacetow</groupId>
      <artifactId>game</artifactId>
    </dependency>
    <dependency>
      <groupId>dev.spacetow</groupId>
      <artifactId>mcap</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
    </dependency>
  </dependencies>
</project>
