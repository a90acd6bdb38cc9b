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
  <artifactId>trace</artifactId>
  <name>SpaceTow traces</name>
  <description>Trace format, recording, replay, diff and the golden suite.</description>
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
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
    <dependency>
      <groupId>com.google.protobuf</groupId>
      <artifactId>protobuf-java</artifactId>
    </dependency>
    <dependency>
      <groupId>org.jfree</groupId>
      <artifactId>jfreechart</artifactId>
    </dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <!-- The trace schemas (src/main/proto) are the single source of truth: Java classes and field numbers come from them. -->
        <groupId>io.github.ascopes</groupId>
        <artifactId>protobuf-maven-plugin</artifactId>
        <configuration>
          <protocVersion>${protobuf.version}</protocVersion>
        </configuration>
        <executions>
          <execution>
            <goals><goal>generate</goal></goals>
          </execution>
        </executions>
      </plugin>
      <plugin>
        <!-- Test fixtures (divergent traces, golden fixtures) shared with the modules downstream. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
    <resources>
      <resource>
        <directory>src/main/resources</directory>
        <excludes><exclude>spacetow/trace/version.properties</exclude></excludes>
      </resource>
      <resource>
        <!-- Only the version file is filtered: the schemas must stay byte for byte as published. -->
        <directory>src/main/resources</directory>
        <filtering>true</filtering>
        <includes><include>spacetow/trace/version.properties</include></includes>
      </resource>
    </resources>
  </build>
</project>
