package spacetow.level;

import static org.junit.jupiter.api.Assertions.assertEquals;
import static org.junit.jupiter.api.Assertions.assertFalse;
import static org.junit.jupiter.api.Assertions.assertThrows;
import static org.junit.jupiter.api.Assertions.assertTrue;

import crappy.math.Vec2;
import org.junit.jupiter.api.Test;
import spacetow.input.FormatException;

class LevelCatalogTest {
    private final LevelCatalog catalog = LevelCatalog.shipped();

    @Test
    void threeLevelsInPlayOrder() {
        assertEquals(3, catalog.size());
        assertEquals("level1", catalog.level(0).id());
        assertEquals("level2", catalog.level(1).id());
        assertEquals("level3", catalog.level(2).id());
        assertEquals(2, catalog.indexOf("level3"));
    }

    @Test
    void everyLevelUsesSpaceTowGravityAndDefaultTiming() {
        for (LevelDef level : catalog.levels()) {
            WorldDef world = level.scene().world();
            assertTrue(world.gravity().bitEquals(new Vec2(0.0, -0.95)), level.id());
            assertEquals(WorldDef.DEFAULT_DELTA_T, world.deltaT(), 0.0);
            assertEquals(WorldDef.DEFAULT_ITERATIONS, world.iterations());
            assertEquals(WorldDef.DEFAULT_SUBSTEPS, world.substeps());
        }
    }

    @Test
    void finishLineIsNearTheShipsStart() {
        // "past an invisible finish line, near where the player started": within half a screen height.
        for (LevelDef level : catalog.levels()) {
            Vec2 mid = level.finishStart().plus(level.finishEnd()).times(0.5);
            assertTrue(mid.distance(level.ship().position()) < 5.0, level.id());
        }
    }

    @Test
    void onlyTheThirdLevelHasAnInterlude() {
        assertTrue(catalog.level(0).interludes().isEmpty());
        assertTrue(catalog.level(1).interludes().isEmpty());
        assertFalse(catalog.level(2).interludes().isEmpty());
    }

    @Test
    void unknownLevelIdListsTheKnownOnes() {
        IllegalArgumentException e = assertThrows(IllegalArgumentException.class, () -> catalog.byId("level9"));
        assertEquals("no level 'level9', expected one of level1, level2, level3", e.getMessage());
        assertThrows(IllegalArgumentException.class, () -> catalog.level(3));
    }

    @Test
    void aNewLevelIsJustAFileAndAnIndexLine() {
        LevelCatalog extra = LevelCatalog.load(getClass().getClassLoader(), "catalogs/good/");
        assertEquals(1, extra.size());
        assertEquals("extra", extra.level(0).id());
        assertEquals("An extra level", extra.level(0).title());
    }

    @Test
    void indexNamingAMissingFileIsLocated() {
        FormatException e = assertThrows(FormatException.class,
                () -> LevelCatalog.load(getClass().getClassLoader(), "catalogs/missing/"));
        assertEquals("catalogs/missing/index.json:4:14: levels[0] names a missing file 'catalogs/missing/nowhere.json'",
                e.getMessage());
    }

    @Test
    void indexListingALevelTwiceIsLocated() {
        FormatException e = assertThrows(FormatException.class,
                () -> LevelCatalog.load(getClass().getClassLoader(), "catalogs/twice/"));
        assertEquals("catalogs/twice/index.json:5:14: levels[1] 'one.json' is listed twice, expected each level once",
                e.getMessage());
    }
}
