package spacetow.game;

import static org.junit.jupiter.api.Assertions.assertEquals;

import java.io.IOException;
import java.nio.charset.StandardCharsets;
import java.nio.file.Files;
import java.nio.file.Path;
import java.util.ArrayList;
import java.util.List;
import java.util.regex.Matcher;
import java.util.regex.Pattern;
import java.util.stream.Stream;
import org.junit.jupiter.api.Test;

/**
 * The determinism contract (docs/determinism.md) for the game's sources: no {@code Math}
 * transcendental functions (StrictMath through DMath only), no hash-ordered collections, no wall
 * clock, unseeded randomness or parallel streams.
 */
class DeterminismRulesTest {
    private static final Pattern BANNED = Pattern.compile(
            "(?<![A-Za-z])Math\\.(sin|cos|tan|asin|acos|atan|atan2|sinh|cosh|tanh|exp|expm1|log|log10|log1p|pow|hypot|cbrt|random)\\("
                    + "|(?<![A-Za-z])HashMap|(?<![A-Za-z])HashSet|ThreadLocalRandom|new Random\\("
                    + "|System\\.currentTimeMillis|System\\.nanoTime|Instant\\.now|parallelStream|\\.parallel\\(");

    @Test
    void gameSourcesFollowTheDeterminismContract() throws IOException {
        Path main = Path.of(System.getProperty("spacetow.repo.root", ".."), "game", "src", "main", "java");
        List<String> violations = new ArrayList<>();
        try (Stream<Path> files = Files.walk(main)) {
            for (Path file : files.filter(p -> p.toString().endsWith(".java")).sorted().toList()) {
                List<String> lines = Files.readAllLines(file, StandardCharsets.UTF_8);
                for (int i = 0; i < lines.size(); i++) {
                    Matcher m = BANNED.matcher(lines.get(i));
                    if (m.find()) {
                        violations.add(main.relativize(file) + ":" + (i + 1) + ": " + m.group());
                    }
                }
            }
        }
        assertEquals(List.of(), violations);
    }
}
