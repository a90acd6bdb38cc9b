package crappy.determinism;

import java.io.File;
import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.LinkedHashMap;
import java.util.List;
import java.util.Map;
import java.util.Optional;
import java.util.stream.Stream;

/**
 * The JDKs the cross-JVM determinism tests run child JVMs on: the running one, then one JDK of
 * every other feature release found beside it (the folder holding {@code java.home}, e.g.
 * {@code /usr/lib/jvm}) or listed, path-separated, in {@code crappy.test.extraJavaHomes}. Found by
 * discovery, so a machine with another layout or other versions tests what it has.
 */
public final class Jdks {
    private Jdks() {
    }

    /** Java homes in a stable order: the running JDK first, then by folder name. */
    public static List<String> homes() {
        Path running = realPath(Path.of(System.getProperty("java.home")));
        Map<String, Path> byRelease = new LinkedHashMap<>();
        byRelease.put(release(running).orElse("running"), running);
        for (Path candidate : candidates(running)) {
            release(candidate).ifPresent(release -> byRelease.putIfAbsent(release, candidate));
        }
        return byRelease.values().stream().map(Path::toString).toList();
    }

    private static List<Path> candidates(Path running) {
        List<Path> out = new ArrayList<>();
        for (String listed : System.getProperty("crappy.test.extraJavaHomes", "").split(File.pathSeparator)) {
            if (!listed.isBlank()) {
                out.add(Path.of(listed));
            }
        }
        Path folder = running.getParent();
        if (folder != null && Files.isDirectory(folder)) {
            try (Stream<Path> entries = Files.list(folder)) {
                entries.sorted().forEach(out::add);
            } catch (IOException e) {
                throw new UncheckedIOException(e);
            }
        }
        return out.stream().filter(home -> Files.isExecutable(home.resolve("bin").resolve("java")))
                .map(Jdks::realPath).distinct().toList();
    }

    /** The feature release ("17", "25") from the JDK's {@code release} file, if it has one. */
    private static Optional<String> release(Path home) {
        Path file = home.resolve("release");
        if (!Files.isRegularFile(file)) {
            return Optional.empty();
        }
        try (Stream<String> lines = Files.lines(file)) {
            return lines.filter(line -> line.startsWith("JAVA_VERSION="))
                    .map(line -> line.substring("JAVA_VERSION=".length()).replace("\"", ""))
                    .map(version -> version.split("[.+-]")[0]).findFirst();
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    private static Path realPath(Path path) {
        try {
            return path.toRealPath();
        } catch (IOException e) {
            return path.toAbsolutePath().normalize();
        }
    }
}
