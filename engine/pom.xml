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
  <artifactId>engine</artifactId>
  <name>CRAPPY engine</name>
  <description>Deterministic double-precision 2D rigid-body engine. No runtime dependencies.</description>

  <properties>
    <!-- JDKs the cross-JVM determinism tests run on besides the ones found beside the running JDK
         (path-separated, e.g. -Dcrappy.test.extraJavaHomes=/opt/jdk-21). -->
    <crappy.test.extraJavaHomes></crappy.test.extraJavaHomes>
  </properties>

  <dependencies>
    <dependency>
      <groupId>com.tngtech.archunit</groupId>
      <artifactId>archunit-junit5</artifactId>
      <scope>test</scope>
    </dependency>
    <dependency>
      <!-- Property tests: the broad phase against brute force over generated scenes. -->
      <groupId>net.jqwik</groupId>
      <artifactId>jqwik</artifactId>
      <scope>test</scope>
    </dependency>
  </dependencies>
  <build>
    <plugins>
      <plugin>
        <groupId>org.apache.maven.plugins</groupId>
        <artifactId>maven-surefire-plugin</artifactId>
        <configuration>
          <systemPropertyVariables>
            <crappy.test.extraJavaHomes>${crappy.test.extraJavaHomes}</crappy.test.extraJavaHomes>
          </systemPropertyVariables>
        </configuration>
      </plugin>
    </plugins>
  </build>
</project>
