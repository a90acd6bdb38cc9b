<?xml version="1.0" encoding="UTF-8"?>
<project xmlns="http://maven.apache.org/POM/4.0.0"
         xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
         xsi:schemaLocation="http://maven.apache.org/POM/4.0.0 https://maven.apache.org/xsd/maven-4.0.0.xsd">
  <modelVersion>4.0.0</modelVersion>
  <parent>
    <groupId>dev.spacetow</groupId>
    <artifactId>spacetow-parent</artifactId>
    <version>0.1.0-SNAPSHOT</version>
  </parent>
  <artifactId>recorder</artifactId>
  <packaging>pom</packaging>
  <name>SpaceTow recorder</name>
  <description>The MCAP library, traces and goldens, benchmarks, the desktop front end and the CLI.</description>
  <modules>
    <module>files</module>
    <module>mcap</module>
    <module>mcap-conformance</module>
    <module>trace</module>
    <module>bench</module>
    <module>desktop</module>
    <module>cli</module>
  </modules>
  <build>
    <plugins>
      <plugin>
        <!-- Reports name dynamic tests by their display names: a golden failure reads "level1/level1-complete". -->
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <statelessTestsetReporter implementation="org.apache.maven.plugin.surefire.extensions.junit5.JUnit5Xml30StatelessReporter">
            <usePhrasedTestCaseMethodName>true</usePhrasedTestCaseMethodName>
          </statelessTestsetReporter>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
