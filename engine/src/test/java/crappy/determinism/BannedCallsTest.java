package crappy.determinism;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertTrue;

import java.io.IOException;
import java.io.UncheckedIOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.stream.Collectors;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/** engine/ and game/ main sources contain no call that breaks the determinism contract (docs/determinism.md). */
class BannedCallsTest {

    static Path repoRoot() {
        String configured = System.getProperty("spacetow.repo.root");
        if (configured != null && Files.isDirectory(Path.of(configured, "engine"))) {
            return Path.of(configured);
        }
        Path p = Path.of("").toAbsolutePath();
        while (p != null && !Files.isDirectory(p.resolve("engine").resolve("src"))) {
            p = p.getParent();
        }
        if (p == null) {
            throw new IllegalStateException("cannot find the repository root (a directory with engine/src) above "
                    + Path.of("").toAbsolutePath());
        }
        return p;
    }

    @Test
    void engineAndGameSourcesUseNoBannedCall() throws IOException {
        Path root = repoRoot();
        List<BannedCalls.Violation> violations = new ArrayList<>();
        int files = 0;
        for (String module : new String[] {"engine", "game"}) {
            Path sources = root.resolve(module).resolve("src").resolve("main").resolve("java");
            if (!Files.isDirectory(sources)) {
                continue;
            }
            List<Path> javaFiles;
            try (Stream<Path> walk = Files.walk(sources)) {
                javaFiles = walk.filter(f -> f.toString().endsWith(".java")).sorted().collect(Collectors.toList());
            }
            for (Path f : javaFiles) {
                files++;
                violations.addAll(BannedCalls.scan(root.relativize(f).toString(), read(f)));
            }
        }
        assertTrue(files > 10, "scanned only " + files + " files under " + root);
        assertTrue(violations.isEmpty(), "banned calls (docs/determinism.md):\n" + violations.stream()
                .map(Object::toString).collect(Collectors.joining("\n")));
    }

    private static String read(Path f) {
        try {
            return Files.readString(f, StandardCharsets.UTF_8);
        } catch (IOException e) {
            throw new UncheckedIOException(e);
        }
    }

    @Test
    void scannerFindsEachKindOfViolation() {
        String source = String.join("\n",
                "class X {",
                "  double a = Math.sin(1) + Math . pow(2, 3);",
                "  double r = Math.random();",
                "  long t = System.nanoTime();",
                "  java.util.Map<String, Integer> m = new java.util.HashMap<>();",
                "  java.util.Set<Integer> s = list.stream().collect(Collectors.toSet());",
                "  int p = list.parallelStream().count();",
                "  var q = new Random();",
                "}");
        List<BannedCalls.Violation> found = BannedCalls.scan("X.java", source);
        List<Integer> lines = found.stream().map(BannedCalls.Violation::line).distinct().collect(Collectors.toList());
        assertEquals(List.of(2, 3, 4, 5, 6, 7, 8), lines, found.toString());
    }

    @Test
    void scannerIgnoresCommentsLiteralsSafeCallsAndExemptLines() {
        String source = String.join("\n",
                "/** Never Math.sin(x); use DMath. */",
                "class Y {",
                "  // Math.cos(y) would differ between JIT tiers",
                "  String s = \"Math.tan(1) and new HashMap<>()\";",
                "  double a = StrictMath.sin(1) + DMath.cos(2) + Math.sqrt(4) + Math.abs(-1);",
                "  java.util.Map<Integer, Integer> m = new java.util.LinkedHashMap<>();",
                "  java.util.Map<Integer, Integer> t = new java.util.TreeMap<>();",
                "  long start = System.nanoTime(); // determinism-exempt: benchmark timing, not simulation",
                "  String block = \"\"\"",
                "      Math.exp(1)",
                "      \"\"\";",
                "  var seeded = new Random(42);",
                "  java.util.Set<String> lookup = Set.of(\"a\", \"b\");",
                "  EnumMap<K, V> e = new EnumMap<>(K.class); var x = myMap.of(1);",
                "}");
        assertEquals(List.of(), BannedCalls.scan("Y.java", source));
    }

    @Test
    void exemptionNeedsAReason() {
        assertEquals(1, BannedCalls.scan("Z.java", "long t = System.nanoTime(); // determinism-exempt:").size());
    }
}
