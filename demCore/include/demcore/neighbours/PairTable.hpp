#pragma once
// PairTable: the listed particle pairs and their histories, stored as a
// structure of arrays. Pair k is (i[k], j[k], image[k]): j seen from i
// through the domain's transform images()[image[k]]. Its history (the
// tangential, rolling and torsion springs in i's frame, the bridge flag) is
// kept component by component, so that the engine's pair kernel loads and
// stores eight pairs with one vector instruction. Every array is 64-bit
// wide (indices and flags included): with one element size the kernel's
// SIMD lanes are all the same width (8 doubles in an AVX-512 register).
// Pair / history values (getPair, history, setHistory) are the interface
// for everything that is not the kernel (checkpoints, tests, snapshots).
#include "demcore/contact/ContactKinematics.hpp"
#include <cstdint>
#include <vector>

namespace demcore
{

//- Room for per-pair arrays of n pairs: n + n/4 (a list grows a little from
//  build to build), so that the next builds do not reallocate
inline std::size_t roomAhead(std::size_t n) { return n + n/4 + 64; }

//- Capacity for room elements with its memory touched now (the page faults
//  taken here, at a build, not spread over the steps); the contents are kept
template<class Vector> void reserveTouched(Vector& a, std::size_t room)
{
    const std::size_t size = a.size();
    a.reserve(room);
    a.resize(room);
    a.resize(size);
}

class PairTable
{
public:
    //- One listed pair as a value
    struct Pair
    {
        std::int32_t i = 0, j = 0;
        std::int32_t image = 0;
        ContactHistory h;
    };

    std::size_t size() const { return i.size(); }
    void clear() { resize(0); }
    void resize(std::size_t n)
    {
        for (auto* a : {&i, &j, &image, &bridge}) a->resize(n);
        for (auto* a : {&slideX, &slideY, &slideZ, &rollX, &rollY, &rollZ, &twist}) a->resize(n);
    }

    //- Room for n pairs, so that no later resize up to n reallocates: when
    //  there is less, roomAhead(n), touched (reserveTouched); the contents
    //  are kept
    void reserveAhead(std::size_t n)
    {
        if (slideX.capacity() >= n) return;
        const std::size_t room = roomAhead(n);
        for (auto* a : {&i, &j, &image, &bridge}) reserveTouched(*a, room);
        for (auto* a : {&slideX, &slideY, &slideZ, &rollX, &rollY, &rollZ, &twist}) reserveTouched(*a, room);
    }

    //- Replace the contents by a list of pairs
    void assign(const std::vector<Pair>& pairs)
    {
        resize(pairs.size());
        for (std::size_t k = 0; k < pairs.size(); ++k) set(k, pairs[k]);
    }

    Pair getPair(std::size_t k) const
    {
        return Pair{std::int32_t(i[k]), std::int32_t(j[k]), std::int32_t(image[k]), history(k)};
    }
    void set(std::size_t k, const Pair& q)
    {
        i[k] = q.i;
        j[k] = q.j;
        image[k] = q.image;
        setHistory(k, q.h);
    }

    ContactHistory history(std::size_t k) const
    {
        return ContactHistory{Vec3{slideX[k], slideY[k], slideZ[k]}, Vec3{rollX[k], rollY[k], rollZ[k]},
                              twist[k], bridge[k]};
    }
    void setHistory(std::size_t k, const ContactHistory& h)
    {
        slideX[k] = h.slide.x; slideY[k] = h.slide.y; slideZ[k] = h.slide.z;
        rollX[k] = h.roll.x; rollY[k] = h.roll.y; rollZ[k] = h.roll.z;
        twist[k] = h.twist;
        bridge[k] = h.bridge;
    }

    std::vector<std::int64_t> i, j, image;
    std::vector<double> slideX, slideY, slideZ;
    std::vector<double> rollX, rollY, rollZ, twist;
    std::vector<std::int64_t> bridge;
};

} // namespace demcore
