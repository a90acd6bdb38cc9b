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
  <artifactId>mcap-conformance</artifactId>
  <name>MCAP conformance runners</name>
  <description>The read and write runners the MCAP conformance suite drives, over the MCAP library; their tests run the suite.</description>
  <dependencies>
    <dependency>
      <groupId>dev.spacetow</groupId>
      <artifactId>mcap</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>dev.spacetow</groupId>
      <artifactId>mcap</artifactId>
      <version>${project.version}</version>
      <type>test-jar</type>
      <scope>test</scope>
    </dependency>
  </dependencies>
</project>
