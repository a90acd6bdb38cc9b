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
  <artifactId>desktop</artifactId>
  <name>SpaceTow desktop</name>
  <description>The game window, the trace viewer, sound and debug drawing with AWT.</description>
  <dependencies>
    <dependency>
      <groupId>dev.spacetow</groupId>
      <artifactId>trace</artifactId>
    </dependency>
    <dependency>
      <groupId>com.fasterxml.jackson.core</groupId>
      <artifactId>jackson-databind</artifactId>
    </dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <!-- Test fixtures (the virtual display) shared with the modules downstream. -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-jar-plugin</artifactId>
        <executions>
          <execution>
            <goals><goal>test-jar</goal></goals>
          </execution>
        </executions>
      </plugin>
    </plugins>
  </build>
</project>
