#include "demcore/particles/ParticleSet.hpp"
#include <algorithm>
#include <cmath>
#include <tuple>

namespace demcore
{

void ParticleSet::add(const Vec3& pos, double r, double rho, ParticleKind k)
{
    const double m = rho*4.0/3.0*M_PI*r*r*r;
    x.push_back(pos);
    v.push_back({});
    w.push_back({});
    f.push_back({});
    t.push_back({});
    radius.push_back(r);
    mass.push_back(m);
    invMass.push_back(1.0/m);
    invInertia.push_back(1.0/(0.4*m*r*r)); // solid sphere, I = 2/5 m R^2
    kind.push_back(Free);
    setKind(size() - 1, k);
}

void ParticleSet::setKind(std::size_t i, ParticleKind k)
{
    kind[i] = k;
    if (k == Free)
    {
        invMass[i] = 1.0/mass[i];
        invInertia[i] = 1.0/(0.4*mass[i]*radius[i]*radius[i]);
    }
    else
    {
        invMass[i] = 0.0;
        invInertia[i] = 0.0;
        v[i] = {};
        w[i] = {};
    }
}

void ParticleSet::keepOnly(const std::vector<bool>& keep)
{
    std::size_t n = 0;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (!keep[i]) continue;
        x[n] = x[i]; v[n] = v[i]; w[n] = w[i]; f[n] = f[i]; t[n] = t[i];
        radius[n] = radius[i]; mass[n] = mass[i]; invMass[n] = invMass[i];
        invInertia[n] = invInertia[i]; kind[n] = kind[i];
        ++n;
    }
    x.resize(n); v.resize(n); w.resize(n); f.resize(n); t.resize(n);
    radius.resize(n); mass.resize(n); invMass.resize(n); invInertia.resize(n); kind.resize(n);
}

void ParticleSet::sortInLayers(double h)
{
    struct Key { long z, y, x; std::size_t id; };
    std::vector<Key> keys(size());
    for (std::size_t i = 0; i < size(); ++i)
        keys[i] = {long(std::floor(x[i].z/h)), long(std::floor(x[i].y/h)), long(std::floor(x[i].x/h)), i};
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b)
              { return std::tie(a.z, a.y, a.x, a.id) < std::tie(b.z, b.y, b.x, b.id); });
    ParticleSet s;
    auto take = [&](auto& to, const auto& from) { to.resize(size()); for (std::size_t k = 0; k < size(); ++k) to[k] = from[keys[k].id]; };
    take(s.x, x); take(s.v, v); take(s.w, w); take(s.f, f); take(s.t, t);
    take(s.radius, radius); take(s.mass, mass); take(s.invMass, invMass); take(s.invInertia, invInertia);
    take(s.kind, kind);
    *this = std::move(s);
}

double ParticleSet::kineticEnergy() const
{
    double e = 0.0;
    for (std::size_t i = 0; i < size(); ++i)
    {
        if (kind[i] != Free) continue;
        e += 0.5*mass[i]*norm2(v[i]) + 0.5*0.4*mass[i]*radius[i]*radius[i]*norm2(w[i]);
    }
    return e;
}

std::size_t ParticleSet::countKind(ParticleKind k) const
{
    std::size_t n = 0;
    for (auto c : kind) n += (c == k);
    return n;
}

} // namespace demcore
